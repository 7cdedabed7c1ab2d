// The DC-bus store along a replay: its planned schedule of bus powers (a function of time, the
// plan's intervals) integrated over the replay's own samples, so that the replay's grid energy
// counts the store and its state of charge is checked to stay in [0, capacity].
#pragma once

#include "stsopt/verify.h"
#include "verify/planned_trajectory.h"

namespace stsopt {

// Sets m's has_storage, storage_energy, lowest_charge and highest_charge (nothing without
// drives.storage).
void MeasureReplayStorage(const Scenario& scenario, const PlannedTrajectory& plan,
                          const Replay& replay, ReplayMeasures* m);

}  // namespace stsopt
