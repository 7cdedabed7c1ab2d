#include "verify/replay_measures.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/crane_model.h"
#include "model/drive_losses.h"
#include "verify/clearance.h"
#include "verify/replay_storage.h"
#include "verify/simpson.h"

namespace stsopt {
namespace {

// What drive `drive` draws from the grid at a replay sample, its losses included.
double SuppliedPowerOf(const Scenario& scenario, const double* time_state, const double* inputs,
                       int drive) {
  using namespace model;
  const double* x = time_state;
  return PowerBalanceAt(scenario, x[kSpeed], x[kRope], x[kRopeRate], x[kSway], x[kSwayRate],
                        inputs[kTrolleyForce], inputs[kHoistForce])
      .drive_grid[drive];
}

}  // namespace

ReplayMeasures MeasureReplay(const Scenario& scenario, const PlannedTrajectory& plan,
                             const Replay& replay) {
  using namespace model;
  ReplayMeasures m;
  m.replayed = true;
  m.steps = replay.steps;
  m.final_time = replay.samples.back().t;
  const double* end = replay.samples.back().state;
  m.end_position_error = end[kPosition] - scenario.end.x;
  m.end_speed_error = end[kSpeed];
  m.end_depth_error = end[kDepth] - scenario.end.depth;
  m.end_depth_rate_error = end[kDepthRate];
  m.end_rope_error = end[kRope] - scenario.end.depth;
  m.end_rope_rate_error = end[kRopeRate];
  m.end_sway_error = end[kSway];
  m.end_sway_rate_error = end[kSwayRate];

  const Clearance worst = ReplayClearance(scenario.PointPayload(), replay.samples);
  m.clearance = worst.value;
  m.clearance_x = worst.x;
  m.clearance_t = worst.t;
  m.hits_stack = m.clearance < 0.0;

  const Limits& limits = scenario.limits;
  PlanDeviation& deviation = m.deviation;
  for (const ReplaySample& sample : replay.samples) {
    const double* q = sample.state;
    m.rope_violation = std::max({m.rope_violation, limits.rope_length.min - q[kRope],
                                 q[kRope] - limits.rope_length.max});
    m.sway_violation = std::max(m.sway_violation, std::fabs(q[kSway]) - limits.sway_angle);
    m.min_depth_violation = std::max(m.min_depth_violation, limits.min_depth - q[kDepth]);
    const std::array<double, kReplayStates> p = plan.StateAt(sample.interval, sample.t);
    const auto worse = [](double* largest, double difference) {
      *largest = std::max(*largest, std::fabs(difference));
    };
    // The speeds against the speed loops' references, everywhere.
    worse(&deviation.trolley_speed, TrolleySpeedOf(q) - TrolleySpeedOf(p.data()));
    worse(&deviation.rope_speed, q[kRopeRate] - p[kRopeRate]);
    // The positions at the switch times only, against the plan's node values: in between, the
    // plan's own polynomials disagree with the integral of its speeds by up to a quarter of an
    // interval's change for degree 1 (0.9 m of rope in a 3.7 m first-interval hoist at 50 m).
    const double node_time = plan.switch_times()[sample.interval];
    if (sample.t != node_time && sample.t != plan.switch_times()[sample.interval + 1]) continue;
    worse(&deviation.trolley_position, TrolleyPositionOf(q) - TrolleyPositionOf(p.data()));
    worse(&deviation.rope, q[kRope] - p[kRope]);
    worse(&deviation.payload_position, q[kPosition] - p[kPosition]);
    worse(&deviation.payload_depth, q[kDepth] - p[kDepth]);
  }

  // The replay energy is a quadrature over the uniform samples, not two more ODE states:
  // max(P, gamma P) has a kink wherever P changes sign, which would make the error controller
  // chase the kinks and let the energy states steer the step size of the dynamics. The samples
  // are hit exactly, so Simpson's rule is fourth order on the smooth parts and second order
  // across a kink, far below the tolerance that matters here (and each interval is integrated
  // on its own, so the power's jumps at the switch times fall on panel ends).
  const std::vector<double>& switch_times = plan.switch_times();
  std::vector<double> values[kNumDrives];
  auto close_interval = [&](int k) {
    if (values[0].size() < 2) return;
    const double spacing = (switch_times[k + 1] - switch_times[k]) / (values[0].size() - 1);
    for (int d = 0; d < kNumDrives; ++d) {
      m.energy_by_drive[d] += Simpson(values[d], spacing);
      values[d].clear();
    }
  };
  int current = 0;
  for (const ReplaySample& sample : replay.samples) {
    if (!sample.on_uniform_grid) continue;
    if (sample.interval != current) {
      close_interval(current);
      current = sample.interval;
    }
    for (int d = 0; d < kNumDrives; ++d)
      values[d].push_back(SuppliedPowerOf(scenario, sample.state, sample.force, d));
  }
  close_interval(current);
  MeasureReplayStorage(scenario, plan, replay, &m);
  m.energy = m.energy_by_drive[0] + m.energy_by_drive[1] +
             scenario.drives.auxiliary_power * m.final_time + m.storage_energy;
  return m;
}

}  // namespace stsopt
