// What the solution writer shares with the solution reader.
#pragma once

#include <vector>

#include "stsopt/solve.h"

namespace stsopt::io {

// One trajectory row, in the order of TrajectoryColumns().
std::vector<double> TrajectoryRow(const TrajectoryPoint& point);

}  // namespace stsopt::io
