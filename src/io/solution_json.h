// What the solution writer shares with the solution reader.
#pragma once

#include <string>
#include <vector>

#include "stsopt/solve.h"

namespace stsopt::io {

// One trajectory row, in the order of TrajectoryColumns().
std::vector<double> TrajectoryRow(const TrajectoryPoint& point);
// The inverse: sets the columns' fields of *point from `row`; the others stay, but for a row of
// kColumnsBeforePhase numbers the phase is the spatial one.
void SetTrajectoryRow(const std::vector<double>& row, TrajectoryPoint* point);

// Files written before the time phases (issue 9) have every column up to "phase", which they
// lack; files written before the DC-bus store (issue 12) every column up to "P_storage".
inline constexpr int kColumnsBeforePhase = 21;
inline constexpr int kColumnsBeforeStorage = kColumnsBeforePhase + 1;
inline constexpr int kTrajectoryColumns = kColumnsBeforeStorage + 2;

// The trajectory's first `columns` columns as trajectory.csv holds them, and its SHA-256 as
// solution.json records it ("trajectory_csv_sha256"); all columns by default.
std::string TrajectoryToCsv(const Solution& solution, int columns);
std::string TrajectoryCsvSha256(const Solution& solution, int columns = kTrajectoryColumns);

}  // namespace stsopt::io
