// The front once solved: dominance, trade-offs between highlighted points, labels, report.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "stsopt/pareto.h"
#include "util/format.h"
#include "pareto/highlight_units.h"

namespace stsopt {

const char* ToString(StartKind start) {
  switch (start) {
    case StartKind::kCold: return "cold";
    case StartKind::kWarm: return "warm";
    case StartKind::kColdAfterWarm: return "cold_after_warm";
  }
  return "cold";
}

std::vector<double> DefaultParetoAlphas() {
  std::vector<double> alphas;
  for (int percent = 1; percent <= 99; ++percent) alphas.push_back(percent / 100.0);
  return alphas;
}

std::vector<double> DefaultHighlights(const std::vector<double>& alphas) {
  std::vector<double> sorted = alphas;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> highlight;
  if (sorted.empty()) return highlight;
  for (size_t i : {size_t{0}, (sorted.size() - 1) / 2, sorted.size() - 1})
    if (highlight.empty() || highlight.back() != sorted[i]) highlight.push_back(sorted[i]);
  return highlight;
}

std::string AlphaLabel(double alpha) {
  // The shortest of %.2f .. %.6f that reads back as the same double (to 1e-12).
  for (int decimals = 2; decimals < 6; ++decimals) {
    const std::string label = util::Format("%.*f", decimals, alpha);
    if (std::fabs(std::stod(label) - alpha) <= 1e-12) return label;
  }
  return util::Format("%.6f", alpha);
}

std::string Tradeoff::Sentence() const {
  const char* energy_word = energy_saving >= 0 ? "less" : "more";
  const char* time_word = time_increase_percent >= 0 ? "longer" : "shorter";
  // A reference energy of 0 J has no percentages: say the difference, in kWh or J.
  const std::string amount =
      std::isfinite(energy_saving_percent)
          ? util::Format("%.1f %%", std::fabs(energy_saving_percent))
          : util::FormatIn(std::fabs(energy_saving), util::EnergyUnitFor(energy_saving));
  return util::Format("alpha = %s uses %s %s energy than alpha = %s and takes %.1f %% %s",
                      AlphaLabel(alpha).c_str(), amount.c_str(), energy_word,
                      AlphaLabel(reference_alpha).c_str(), std::fabs(time_increase_percent),
                      time_word);
}

namespace {

// a < b by more than `relative` of the larger magnitude: sign-safe, so that it also holds for
// the negative energies of a transfer that regenerates more than it uses.
bool ClearlyLess(double a, double b, double relative) {
  constexpr double kTiny = 1e-12;  // [s] or [J]: keeps the margin positive at 0
  return a < b - relative * std::max({std::fabs(a), std::fabs(b), kTiny});
}

}  // namespace

void MarkDominated(std::vector<ParetoPoint>* points) {
  constexpr double kMargin = 1e-6;  // relative: the solver's accuracy on t and E
  for (ParetoPoint& p : *points) {
    p.dominated = false;
    if (!p.converged()) continue;
    for (const ParetoPoint& q : *points) {
      if (!q.converged()) continue;
      if (ClearlyLess(q.final_time, p.final_time, kMargin) &&
          ClearlyLess(q.energy_total(), p.energy_total(), kMargin)) {
        p.dominated = true;
        break;
      }
    }
  }
}

namespace {

const ParetoPoint* FindPoint(const std::vector<ParetoPoint>& points, double alpha) {
  for (const ParetoPoint& p : points)
    if (std::fabs(p.alpha - alpha) <= 1e-9) return &p;
  return nullptr;
}

}  // namespace

std::vector<Tradeoff> ComputeTradeoffs(const std::vector<ParetoPoint>& points,
                                       const std::vector<double>& highlight) {
  std::vector<double> alphas = highlight;
  std::sort(alphas.begin(), alphas.end());
  std::vector<Tradeoff> tradeoffs;
  for (size_t i = 0; i < alphas.size(); ++i) {
    for (size_t j = i + 1; j < alphas.size(); ++j) {
      const ParetoPoint* slow = FindPoint(points, alphas[i]);
      const ParetoPoint* fast = FindPoint(points, alphas[j]);
      if (slow == nullptr || fast == nullptr || !slow->converged() || !fast->converged())
        continue;
      Tradeoff t;
      t.alpha = slow->alpha;
      t.reference_alpha = fast->alpha;
      // Against the magnitude of the reference: a positive saving is less energy even when
      // both energies are negative (net regeneration).
      t.energy_saving = fast->energy_total() - slow->energy_total();
      t.energy_saving_percent = 100.0 * t.energy_saving / std::fabs(fast->energy_total());
      t.time_increase_percent =
          100.0 * (slow->final_time - fast->final_time) / std::fabs(fast->final_time);
      tradeoffs.push_back(t);
    }
  }
  return tradeoffs;
}

util::Unit pareto::HighlightedEnergyUnit(const ParetoFront& front) {
  double largest = 0;
  for (const Solution& s : front.highlighted) {
    if (!s.summary.converged()) continue;
    largest = std::max({largest, std::fabs(s.energy_total()), std::fabs(s.energy_trolley),
                        std::fabs(s.energy_hoist)});
  }
  return util::EnergyUnitFor(largest);
}

int ParetoFront::converged_count() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(),
                                        [](const ParetoPoint& p) { return p.converged(); }));
}

const ParetoPoint* ParetoFront::slowest() const {
  for (const ParetoPoint& p : points)
    if (p.converged()) return &p;
  return nullptr;
}

const ParetoPoint* ParetoFront::fastest() const {
  for (auto p = points.rbegin(); p != points.rend(); ++p)
    if (p->converged()) return &*p;
  return nullptr;
}

const Verification* ParetoFront::verification_of(size_t i) const {
  if (i >= verifications.size() || i >= highlighted.size()) return nullptr;
  if (!highlighted[i].summary.converged()) return nullptr;
  return &verifications[i];
}

std::vector<size_t> ParetoFront::NotVerifiedDeepestLast() const {
  std::vector<size_t> failing;
  for (size_t i = 0; i < highlighted.size(); ++i) {
    const Verification* v = verification_of(i);
    if (v != nullptr && !v->verified()) failing.push_back(i);
  }
  const auto deepest = std::min_element(failing.begin(), failing.end(), [&](size_t a, size_t b) {
    return verifications[a].drive.measures.clearance < verifications[b].drive.measures.clearance;
  });
  if (deepest != failing.end()) std::rotate(deepest, deepest + 1, failing.end());
  return failing;
}

bool ParetoFront::not_verified_at(double alpha) const {
  for (size_t i = 0; i < highlighted.size(); ++i) {
    const Verification* v = verification_of(i);
    if (highlighted[i].scenario.alpha == alpha && v != nullptr) return !v->verified();
  }
  return false;
}

std::string ParetoFront::NotVerifiedNote(const Tradeoff& t) const {
  std::string alphas;
  for (double alpha : {t.alpha, t.reference_alpha})
    if (not_verified_at(alpha)) alphas += (alphas.empty() ? "alpha " : " and ") + AlphaLabel(alpha);
  return alphas.empty() ? "" : " (" + alphas + " NOT verified)";
}

std::string ParetoFront::Report() const {
  int iterations = 0, warm = 0, retried = 0, dominated = 0;
  for (const ParetoPoint& p : points) {
    iterations += p.iterations + p.warm_iterations;
    warm += p.start == StartKind::kWarm;
    retried += p.start == StartKind::kColdAfterWarm;
    dominated += p.dominated;
  }
  const int count = static_cast<int>(points.size());
  std::string out = util::Format(
      "stsopt pareto: %s, %d alphas, %s\n", scenario.name.c_str(), count,
      DiscretizationLabel(scenario.discretization).c_str());
  out += util::Format("  converged    %d of %d (%d dominated)\n", converged_count(), count,
                      dominated);
  out += util::Format("  starts       %d warm, %d cold, %d cold retries after a failed warm "
                      "start\n", warm, count - warm - retried, retried);
  out += util::Format("  iterations   %.1f per alpha on average\n",
                      count > 0 ? static_cast<double>(iterations) / count : 0.0);
  out += util::Format("  wall time    %.2f s on %d worker%s (%d chains)\n", wall_time, jobs,
                      jobs == 1 ? "" : "s", chains);
  for (const ParetoPoint& p : points) {
    if (!p.converged()) {
      out += util::Format("  alpha %s did not converge: %s (%s) %s\n", AlphaLabel(p.alpha).c_str(),
                          ToString(p.status), p.solver_status.c_str(), p.message.c_str());
    }
  }
  const util::Unit energy = pareto::HighlightedEnergyUnit(*this);
  for (size_t i = 0; i < highlighted.size(); ++i) {
    const Solution& s = highlighted[i];
    if (!s.summary.converged()) continue;
    const Verification* v = verification_of(i);
    const std::string verdict =
        v == nullptr ? "not verified (skipped)"
        : v->verified()
            ? util::Format("verified: drive replay clearance %+.1f mm, end speed %+.1f mm/s",
                           1e3 * v->drive.measures.clearance,
                           1e3 * v->drive.measures.end_speed_error)
            : "the plan's numbers, NOT verified: " + v->reason;
    out += util::Format("  alpha %-5s  final time %.4f s, energy %s; %s\n",
                        AlphaLabel(s.scenario.alpha).c_str(), s.final_time,
                        util::FormatIn(s.energy_total(), energy).c_str(), verdict.c_str());
  }
  for (const Tradeoff& t : tradeoffs) out += "  " + t.Sentence() + NotVerifiedNote(t) + "\n";
  return out;
}

}  // namespace stsopt
