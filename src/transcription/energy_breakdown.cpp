#include "transcription/energy_breakdown.h"

#include <algorithm>
#include <vector>

#include "model/drive_losses.h"
#include "transcription/storage_outcome.h"
#include "verify/simpson.h"

namespace stsopt::transcription {

EnergyLosses LossesOf(const CollocationProblem& problem, const double* x, int steps) {
  using namespace model;
  EnergyLosses losses;
  const Scenario& scenario = problem.scenario();
  double s[kNumTimePhaseStates], u[kNumInputs];
  std::vector<double> copper, friction, conversion;
  for (int k = 0; k < problem.num_move_intervals(); ++k) {
    problem.MoveInputsOf(x, k, u);
    copper.clear();
    friction.clear();
    conversion.clear();
    for (int j = 0; j <= steps; ++j) {
      const double tau = static_cast<double>(j) / steps;
      problem.MoveStateAt(x, k, tau, s);
      const double rate = problem.MoveTimeRate(x, k, tau);
      const PowerBalance balance =
          PowerBalanceAt(scenario, s[kSpatialSpeed], s[kSpatialRope], s[kSpatialRopeRate],
                         s[kSpatialSway], s[kSpatialSwayRate], u[kTrolleyForce], u[kHoistForce]);
      copper.push_back(balance.copper * rate);
      friction.push_back(balance.friction * rate);
      conversion.push_back(balance.conversion * rate);
    }
    losses.copper += Simpson(copper, 1.0 / steps);
    losses.friction += Simpson(friction, 1.0 / steps);
    losses.conversion += Simpson(conversion, 1.0 / steps);
  }
  return losses;
}

PowerPeaks PeaksOf(const CollocationProblem& problem, const double* x) {
  using namespace model;
  PowerPeaks peaks;
  const Scenario& scenario = problem.scenario();
  std::vector<double> points = {0.0};
  for (double tau : problem.collocation_points()) points.push_back(tau);
  points.push_back(1.0);
  double s[kNumTimePhaseStates], u[kNumInputs];
  for (int k = 0; k < problem.num_move_intervals(); ++k) {
    problem.MoveInputsOf(x, k, u);
    const double storage = StoragePowerOf(problem, x, k);
    for (double tau : points) {
      problem.MoveStateAt(x, k, tau, s);
      const PowerBalance b =
          PowerBalanceAt(scenario, s[kSpatialSpeed], s[kSpatialRope], s[kSpatialRopeRate],
                         s[kSpatialSway], s[kSpatialSwayRate], u[kTrolleyForce], u[kHoistForce]);
      const double trolley = b.mechanical[kTrolleyDrive], hoist = b.mechanical[kHoistDrive];
      peaks.trolley = std::max(peaks.trolley, trolley);
      peaks.hoist = std::max(peaks.hoist, hoist);
      const double grid = b.grid + storage;  // the net the grid sees
      peaks.grid = std::max(peaks.grid, grid);
      peaks.grid_without_storage = std::max(peaks.grid_without_storage, b.grid);
      peaks.trolley_regenerating = std::min(peaks.trolley_regenerating, trolley);
      peaks.hoist_regenerating = std::min(peaks.hoist_regenerating, hoist);
      peaks.grid_regenerating = std::min(peaks.grid_regenerating, grid);
      peaks.trolley_grid = std::max(peaks.trolley_grid, b.drive_grid[kTrolleyDrive]);
      peaks.hoist_grid = std::max(peaks.hoist_grid, b.drive_grid[kHoistDrive]);
    }
  }
  return peaks;
}

}  // namespace stsopt::transcription
