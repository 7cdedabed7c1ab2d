// The rate target's search over alpha (README, "The rate target").
#include "bay/target_rate.h"

#include <cstdlib>

#include "util/format.h"

namespace stsopt::bay {

double ShortAlphaInside(double lower, double upper) {
  const double middle = 0.5 * (lower + upper);
  const double quarter = 0.25 * (upper - lower);
  for (int decimals = 1; decimals <= 6; ++decimals) {
    const double snapped = std::strtod(util::Format("%.*f", decimals, middle).c_str(), nullptr);
    if (snapped >= lower + quarter && snapped <= upper - quarter) return snapped;
  }
  return middle;
}

std::optional<double> NextTargetAlpha(const std::vector<PlanTotals>& totals, double target) {
  for (size_t i = 0; i + 1 < totals.size(); ++i) {
    const PlanTotals& lower = totals[i];
    const PlanTotals& upper = totals[i + 1];
    if (!lower.complete() || !upper.complete()) continue;
    if (lower.moves_per_hour >= target || upper.moves_per_hour < target) continue;
    if (upper.alpha - lower.alpha < kMinTargetBracket) return std::nullopt;
    return ShortAlphaInside(lower.alpha, upper.alpha);
  }
  return std::nullopt;
}

TargetChoice ChooseTarget(const std::vector<PlanTotals>& totals, double target) {
  TargetChoice choice;
  choice.target = target;
  double least_energy = 0.0;  // [J] of the choice so far
  for (const PlanTotals& t : totals) {
    if (!t.complete() || t.moves_per_hour < target) continue;
    if (choice.met && t.energy >= least_energy) continue;  // ascending alphas: ties keep the lower
    choice.met = true;
    choice.alpha = t.alpha;
    choice.moves_per_hour = t.moves_per_hour;
    choice.energy_per_move = t.energy_per_move;
    least_energy = t.energy;
  }
  return choice;
}

}  // namespace stsopt::bay
