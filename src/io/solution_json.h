// What the solution writer shares with the solution reader.
#pragma once

#include <string>
#include <vector>

#include "stsopt/solve.h"

namespace stsopt::io {

// One trajectory row, in the order of TrajectoryColumns().
std::vector<double> TrajectoryRow(const TrajectoryPoint& point);
// The inverse: sets the columns' fields of *point from `row`; the others stay.
void SetTrajectoryRow(const std::vector<double>& row, TrajectoryPoint* point);

// SHA-256 of TrajectoryToCsv(solution), as solution.json records it ("trajectory_csv_sha256").
std::string TrajectoryCsvSha256(const Solution& solution);

}  // namespace stsopt::io
