// A plan's totals per alpha (src/bay/plan_totals.h).
#include "bay/plan_totals.h"

#include <algorithm>
#include <vector>

namespace stsopt::bay {
namespace {

PlanTotals TotalsOf(const std::vector<LegResult>& legs, double alpha, int moves) {
  PlanTotals totals;
  totals.alpha = alpha;
  for (const LegResult& leg : legs) {
    if (leg.alpha != alpha) continue;
    ++totals.legs;
    if (!leg.converged()) continue;
    ++totals.converged;
    if (leg.verified) ++totals.verified;
    totals.time += leg.time;
    totals.energy += leg.energy;
    totals.peak_power = std::max(totals.peak_power, leg.peak_power);
  }
  if (totals.time > 0.0) totals.moves_per_hour = moves * 3600.0 / totals.time;
  totals.energy_per_move = totals.energy / moves;
  return totals;
}

}  // namespace

void UpdatePlanTotals(BayPlan* plan) {
  // Stable: each alpha's legs keep their order.
  std::stable_sort(plan->legs.begin(), plan->legs.end(),
                   [](const LegResult& a, const LegResult& b) { return a.alpha < b.alpha; });
  std::sort(plan->alphas.begin(), plan->alphas.end());
  plan->totals.clear();
  for (double alpha : plan->alphas)
    plan->totals.push_back(TotalsOf(plan->legs, alpha, plan->moves));
}

}  // namespace stsopt::bay
