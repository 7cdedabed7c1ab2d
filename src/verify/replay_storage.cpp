#include "verify/replay_storage.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stsopt {

void MeasureReplayStorage(const Scenario& scenario, const PlannedTrajectory& plan,
                          const Replay& replay, ReplayMeasures* m) {
  if (!scenario.drives.storage) return;
  const DcBusStorage& store = *scenario.drives.storage;
  const double eta = std::sqrt(store.efficiency);  // each way, as in the plan
  const std::vector<double>& times = plan.switch_times();
  const auto& powers = plan.storage_powers();
  // The charge and bus energy at each interval's start, integrated here on their own.
  const int intervals = static_cast<int>(powers.size());
  std::vector<double> charge(intervals + 1, store.initial_charge), bus(intervals + 1, 0.0);
  for (int k = 0; k < intervals; ++k) {
    const double elapsed = times[k + 1] - times[k];
    charge[k + 1] = charge[k] + (eta * powers[k][0] - powers[k][1] / eta) * elapsed;
    bus[k + 1] = bus[k] + (powers[k][0] - powers[k][1]) * elapsed;
  }
  m->has_storage = true;
  m->lowest_charge = m->highest_charge = store.initial_charge;
  double end_time = times.front();
  for (const ReplaySample& sample : replay.samples) {
    const int k = std::clamp(sample.interval, 0, intervals - 1);
    const double t = std::clamp(sample.t, times[k], times[k + 1]);
    const double soc = charge[k] + (eta * powers[k][0] - powers[k][1] / eta) * (t - times[k]);
    m->lowest_charge = std::min(m->lowest_charge, soc);
    m->highest_charge = std::max(m->highest_charge, soc);
    end_time = std::max(end_time, sample.t);
  }
  // Up to where the replay ran (its final time is the plan's when it completes).
  int last = 0;
  while (last < intervals && times[last + 1] <= end_time) ++last;
  m->storage_energy = bus[last];
  if (last < intervals)
    m->storage_energy += (powers[last][0] - powers[last][1]) * (end_time - times[last]);
}

}  // namespace stsopt
