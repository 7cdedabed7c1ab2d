// The drive-level replay: the crane's time model with a PI speed loop around each drive's
// planned force (see SpeedLoops in stsopt/verify.h).
#include <algorithm>
#include <array>

#include "model/crane_model.h"
#include "stsopt/verify.h"
#include "verify/interval_integration.h"
#include "verify/planned_trajectory.h"

namespace stsopt {
namespace {

// The crane's states, then the two speed-error integrals q (trolley, hoist) [m].
constexpr int kDriveStates = kReplayStates + 2;
using DriveState = std::array<double, kDriveStates>;

struct DriveCommand {
  double force[2];      // applied, after clipping [N]
  double unclipped[2];  // what the loop asked for [N]
  double error[2];      // speed error in the force's direction [m/s]
};

struct DriveSystem {
  const CraneParameters* crane;
  const std::vector<std::array<double, 2>>* planned_forces;
  const SpeedReferenceAt* reference;
  const SpeedLoops* loops;
  int interval = 0;

  void SetInterval(int k) { interval = k; }

  DriveCommand CommandAt(const DriveState& x, double t) const {
    using namespace model;
    const SpeedReference ref = (*reference)(interval, t);
    DriveCommand c;
    c.error[kTrolleyDrive] = ref.trolley_speed - TrolleySpeedOf(x.data());
    c.error[kHoistDrive] = x[kRopeRate] - ref.rope_speed;  // the hoist pulls toward -dl
    for (int d = 0; d < kNumDrives; ++d) {
      c.unclipped[d] = (*planned_forces)[interval][d] + loops->proportional[d] * c.error[d] +
                       loops->integral[d] * x[kReplayStates + d];
      c.force[d] = std::clamp(c.unclipped[d], loops->force_limits[d].min,
                              loops->force_limits[d].max);
    }
    return c;
  }

  void operator()(const DriveState& x, DriveState& dxdt, double t) const {
    const DriveCommand c = CommandAt(x, t);
    model::TimeDynamics(*crane, x.data(), c.force, dxdt.data());
    for (int d = 0; d < model::kNumDrives; ++d) {
      const double kp = loops->proportional[d];
      const double wind_back = kp > 0.0 ? (c.force[d] - c.unclipped[d]) / kp : 0.0;
      dxdt[kReplayStates + d] = c.error[d] + wind_back;
    }
  }
};

}  // namespace

SpeedLoops SpeedLoopsFor(const Scenario& scenario) {
  using namespace model;
  SpeedLoops loops;
  const double w = scenario.drives.speed_loop_bandwidth;
  loops.bandwidth = w;
  loops.effective_mass[kTrolleyDrive] = scenario.crane.trolley_mass + scenario.crane.payload_mass;
  loops.effective_mass[kHoistDrive] = scenario.crane.payload_mass;
  for (int d = 0; d < kNumDrives; ++d) {
    loops.proportional[d] = loops.effective_mass[d] * w;
    loops.integral[d] = loops.effective_mass[d] * w * w / 4.0;
  }
  loops.force_limits[kTrolleyDrive] = scenario.limits.trolley_force;
  loops.force_limits[kHoistDrive] = scenario.limits.hoist_force;
  return loops;
}

Replay ReplayDrivesFrom(const CraneParameters& crane,
                        const std::array<double, kReplayStates>& start,
                        const std::vector<double>& switch_times,
                        const std::vector<std::array<double, 2>>& planned_forces,
                        const SpeedReferenceAt& reference, const SpeedLoops& loops,
                        const ReplayOptions& options) {
  Replay replay;
  if (!CheckReplaySetup(switch_times, planned_forces.size(), options, &replay)) return replay;
  if (!reference) {
    replay.failure = "the drive replay needs a speed reference";
    return replay;
  }
  DriveState state{};
  std::copy(start.begin(), start.end(), state.begin());
  DriveSystem system{&crane, &planned_forces, &reference, &loops};
  auto record = [&](double t, int interval, bool on_grid) {
    system.SetInterval(interval);
    const DriveCommand command = system.CommandAt(state, t);
    ReplaySample sample;
    sample.t = t;
    std::copy(state.begin(), state.begin() + kReplayStates, sample.state);
    sample.interval = interval;
    sample.on_uniform_grid = on_grid;
    for (int d = 0; d < model::kNumDrives; ++d) {
      sample.force[d] = command.force[d];
      sample.clipped[d] = command.force[d] != command.unclipped[d];
    }
    replay.samples.push_back(sample);
  };
  IntegrateIntervals(system, &state, switch_times, options, &replay, record);
  return replay;
}

}  // namespace stsopt
