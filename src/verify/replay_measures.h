// What a completed replay (open loop or through the drives) is judged by.
#pragma once

#include "stsopt/scenario.h"
#include "stsopt/verify.h"
#include "verify/planned_trajectory.h"

namespace stsopt {

// End errors, clearance (with the container's footprint), bound violations, energy and the
// deviation from the plan of a completed replay of `scenario`'s move.
ReplayMeasures MeasureReplay(const Scenario& scenario, const PlannedTrajectory& plan,
                             const Replay& replay);

}  // namespace stsopt
