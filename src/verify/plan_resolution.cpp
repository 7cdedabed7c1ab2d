// The two checks of a plan against itself beside the replay: how finely its intervals resolve
// the sway, and whether its objective holds when the drives carry it out (stsopt/verify.h).
#include <algorithm>
#include <cmath>

#include "stsopt/verify.h"

namespace stsopt {

PlanResolution ResolutionOf(const std::vector<double>& switch_times,
                            const std::vector<std::array<double, 2>>& ropes, double gravity) {
  PlanResolution worst;
  if (switch_times.size() != ropes.size() + 1 || !(gravity > 0.0)) return worst;
  for (size_t k = 0; k < ropes.size(); ++k) {
    PlanResolution here;
    here.interval = static_cast<int>(k);
    here.duration = switch_times[k + 1] - switch_times[k];
    here.rope = std::min(ropes[k][0], ropes[k][1]);
    here.period = 2.0 * M_PI * std::sqrt(std::max(here.rope, 0.0) / gravity);
    if (worst.interval < 0 || here.periods() > worst.periods()) worst = here;
  }
  return worst;
}

double ObjectiveGap(const Scenario& scenario, double final_time, double planned_energy,
                    double replayed_energy) {
  const double alpha = scenario.alpha;
  const ObjectiveScales& scales = scenario.objective;
  const double size = alpha * std::fabs(final_time) / scales.time_scale +
                      (1.0 - alpha) * std::fabs(planned_energy) / scales.energy_scale;
  const double change = (1.0 - alpha) * std::fabs(replayed_energy - planned_energy) /
                        scales.energy_scale;
  return size > 0.0 ? change / size : (change > 0.0 ? HUGE_VAL : 0.0);
}

}  // namespace stsopt
