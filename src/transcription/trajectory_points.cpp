#include "transcription/trajectory_points.h"

#include "model/crane_model.h"
#include "model/drive_losses.h"
#include "transcription/storage_outcome.h"

namespace stsopt::transcription {

using model::kNumDrives;
using model::kNumInputs;

std::vector<TrajectoryPoint> TrajectoryOf(const CollocationProblem& problem, const double* x) {
  const Scenario& scenario = problem.scenario();
  std::vector<TrajectoryPoint> points;
  // Every phase has the same Gauss points (the discretization's degree).
  const std::vector<double>& collocation = problem.collocation_points();
  auto add = [&](int k, double tau, bool is_end) {
    double s[kNumTimePhaseStates], u[kNumInputs], z[kNumDrives], power[kNumDrives];
    problem.MoveStateAt(x, k, tau, s);
    problem.MoveInputsOf(x, k, u);
    problem.MoveAuxAt(x, k, tau, z);
    model::SpatialPowers(s, u, power);
    TrajectoryPoint p;
    p.x_p = s[kTimePosition];
    p.t = s[model::kTime];
    p.dx_p = s[model::kSpatialSpeed];
    p.y_p = s[model::kSpatialDepth];
    p.dy_p = s[model::kSpatialDepthRate];
    p.l = s[model::kSpatialRope];
    p.dl = s[model::kSpatialRopeRate];
    p.theta = s[model::kSpatialSway];
    p.dtheta = s[model::kSpatialSwayRate];
    p.E_T = s[model::kTrolleyEnergy];
    p.E_H = s[model::kHoistEnergy];
    p.F_T = u[model::kTrolleyForce];
    p.F_H = u[model::kHoistForce];
    p.P_T = power[model::kTrolleyDrive];
    p.P_H = power[model::kHoistDrive];
    p.z_T = z[model::kTrolleyDrive];
    p.z_H = z[model::kHoistDrive];
    p.stack_height = scenario.StackHeightAt(p.x_p);
    p.clearance = scenario.MaxDepthAt(p.x_p) - p.y_p;
    p.trolley_speed = model::SpatialTrolleySpeed(s);
    p.P_storage = StoragePowerOf(problem, x, k);
    p.SOC = ChargeStateAt(problem, x, k, tau);
    p.P_grid = model::PowerBalanceAt(scenario, p.dx_p, p.l, p.dl, p.theta, p.dtheta, p.F_T,
                                     p.F_H).grid +
               p.P_storage;
    p.phase = problem.PhaseIntervalOf(k).phase;
    p.is_interval_end = is_end;
    p.interval = k;
    points.push_back(p);
  };
  const int intervals = problem.num_move_intervals();
  for (int k = 0; k < intervals; ++k) {
    add(k, 0.0, true);
    for (double tau : collocation) add(k, tau, false);
  }
  add(intervals - 1, 1.0, true);
  return points;
}

}  // namespace stsopt::transcription
