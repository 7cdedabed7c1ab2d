#include <algorithm>

#include "model/crane_model.h"
#include "stsopt/solve.h"

namespace stsopt {

PowerPeaks PeakPowersOf(const Solution& solution) {
  PowerPeaks peaks;
  const Regeneration& gamma = solution.scenario.regeneration;
  for (const TrajectoryPoint& p : solution.trajectory) {
    const double grid = model::SuppliedPower(p.P_T, gamma.trolley) +
                        model::SuppliedPower(p.P_H, gamma.hoist);
    peaks.trolley = std::max(peaks.trolley, p.P_T);
    peaks.hoist = std::max(peaks.hoist, p.P_H);
    peaks.grid = std::max(peaks.grid, grid);
    peaks.trolley_regenerating = std::min(peaks.trolley_regenerating, p.P_T);
    peaks.hoist_regenerating = std::min(peaks.hoist_regenerating, p.P_H);
    peaks.grid_regenerating = std::min(peaks.grid_regenerating, grid);
  }
  return peaks;
}

}  // namespace stsopt
