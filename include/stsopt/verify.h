// Checking a solution in the time domain. A collocation solution only claims that the bounds
// hold at its points and the dynamics at its collocation points; here its piecewise-constant
// inputs are replayed through the original time model (paper eq. 1) with an adaptive,
// error-controlled integrator, and the continuous path is measured against the stacks.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt {

// Time-domain state in the order of paper eq. 1: x_p, dx_p, y_p, dy_p, l, dl, theta, dtheta.
constexpr int kReplayStates = 8;

struct ReplaySample {
  double t = 0.0;
  double state[kReplayStates] = {};
  int interval = 0;              // the input interval this sample belongs to
  bool on_uniform_grid = false;  // one of the interval's uniform time samples (hit exactly)
  double force[2] = {};          // F_T, F_H acting at this sample [N]
  // Drive replay only: the speed loop asked for more than the force limit, which then acted.
  bool clipped[2] = {};
};

struct ReplayOptions {
  double absolute_tolerance = 1e-10;
  double relative_tolerance = 1e-10;
  // Uniform time samples per interval, on top of every integrator step; the integrator stops
  // exactly on each. Even, so that Simpson's rule applies to them.
  int samples_per_interval = 50;
};

struct Replay {
  bool completed = false;  // integrated up to the last switch time
  std::string failure;     // why not, when not
  int steps = 0;           // accepted integrator steps
  // In time order. A switch time appears twice, as the end of one interval and the start of
  // the next, so that each interval's samples can be used with that interval's inputs.
  std::vector<ReplaySample> samples;
};

// Integrates the time model (paper eq. 1) from `start` with inputs[k] = {F_T, F_H} held on
// [switch_times[k], switch_times[k + 1]], stopping exactly at every switch time. switch_times
// has one entry more than inputs and must not decrease.
Replay ReplayInputsFrom(const CraneParameters& crane,
                        const std::array<double, kReplayStates>& start,
                        const std::vector<double>& switch_times,
                        const std::vector<std::array<double, 2>>& inputs,
                        const ReplayOptions& options = {});

// The same from the scenario's start at rest: x_p = start.x, y_p = l = start.depth.
Replay ReplayInputs(const Scenario& scenario, const std::vector<double>& switch_times,
                    const std::vector<std::array<double, 2>>& inputs,
                    const ReplayOptions& options = {});

struct VerifyOptions {
  ReplayOptions replay;
  int polynomial_samples = 200;  // per interval, for the clearance of the collocation states
  int quadrature_steps = 200;    // per interval, for the energy along the collocation states
};

// What the crane really does with a solution's inputs. Lengths in m, angles in rad, SI.
struct Verification {
  bool replayed = false;  // the replay ran to the solution's final time
  int replay_steps = 0;
  double final_time = 0.0;  // where the replay ends: the solution's last switch time [s]

  // Replay end minus target (end.x, end.depth, rope = end.depth, everything else at rest).
  double end_position_error = 0.0;
  double end_speed_error = 0.0;
  double end_depth_error = 0.0;
  double end_depth_rate_error = 0.0;
  double end_rope_error = 0.0;
  double end_rope_rate_error = 0.0;
  double end_sway_error = 0.0;
  double end_sway_rate_error = 0.0;

  // min over the continuous replay of h - s(x_p(t)) - y_p(t), with the step profile of the
  // stacks (on an edge the higher one); negative means the payload is inside a stack.
  double replay_clearance = 0.0;
  double replay_clearance_x = 0.0;
  double replay_clearance_t = 0.0;
  // The same along the collocation state polynomials, between the grid points too.
  double polynomial_clearance = 0.0;
  double polynomial_clearance_x = 0.0;

  // Largest violations of the rope, sway and minimum-depth bounds along the replay (>= 0).
  double rope_violation = 0.0;
  double sway_violation = 0.0;
  double min_depth_violation = 0.0;

  // Integral of max(P, gamma P) dt, trolley + hoist [J]: the solver's epigraph estimate, a
  // fine quadrature along the collocation states, and along the replay.
  double epigraph_energy = 0.0;
  double polynomial_energy = 0.0;
  double replay_energy = 0.0;
  std::array<double, 2> polynomial_energy_by_drive{};  // trolley, hoist
  std::array<double, 2> replay_energy_by_drive{};

  // max over collocation points of |dx_p ds/dx - f| per spatial state, in the order
  // t, dx_p, y_p, dy_p, l, dl, theta, dtheta, E_T, E_H; and the largest of them.
  std::array<double, 10> collocation_defect{};
  double max_collocation_defect = 0.0;

  bool hits_stack = false;  // replay_clearance < 0
  std::string reason;       // why the solution is not verified; empty when it is

  bool verified() const { return replayed && !hits_stack; }
};

// Needs solution.scenario and solution.iterate.x (of the size the scenario's transcription
// has); anything else is reported through replayed = false and reason.
Verification Verify(const Solution& solution, const VerifyOptions& options = {});

// A few lines for people: mm, mm/s, mrad, mrad/s, J.
std::string VerificationReport(const Verification& verification);

}  // namespace stsopt
