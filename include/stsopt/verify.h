// Checking a solution in the time domain. A collocation solution only claims that the bounds
// hold at its points and the dynamics at its collocation points; here its piecewise-constant
// inputs are replayed through the original time model (paper eq. 1) with an adaptive,
// error-controlled integrator, and the continuous path is measured against the stacks.
#pragma once

#include <array>
#include <cmath>
#include <functional>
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

// --- The drive-level replay ---------------------------------------------------------------
// Real crane drives are speed controlled. Each drive applies the planned force as feedforward
// plus a PI controller on its speed error, clipped at its force limit; sway is not fed back.

// The planned speeds the speed loops follow, at time t of input interval `interval`.
struct SpeedReference {
  double trolley_speed = 0.0;  // dx_T/dt = dx_p - sin(theta) dl - l cos(theta) dtheta [m/s]
  double rope_speed = 0.0;     // dl/dt [m/s]
};
using SpeedReferenceAt = std::function<SpeedReference(int interval, double t)>;

// The two speed loops, trolley then hoist. Each drive's speed error e is taken in the direction
// its force pulls: trolley e = dx_T,ref - dx_T, hoist e = dl - dl_ref (hoisting is -dl). It
// applies F = clip(F_plan + Kp e + Ki q) with dq/dt = e + (F - F_unclipped) / Kp: the integrator
// is wound back while the force is clipped (back-calculation anti-windup, tracking time
// Kp / Ki), so it does not keep growing against a limit.
struct SpeedLoops {
  double bandwidth = 0.0;                  // [rad/s]
  std::array<double, 2> effective_mass{};  // the mass each loop is tuned on [kg]
  std::array<double, 2> proportional{};    // Kp [N s/m]
  std::array<double, 2> integral{};        // Ki [N/m]
  std::array<Range, 2> force_limits{};     // [N]
};

// Kp = m_eff w, Ki = m_eff w^2 / 4 with w = drives.speed_loop_bandwidth: on a mass m_eff the
// loop crosses over at about w, with a double closed-loop pole at -w/2 (critically damped) and
// the integral corner a factor 4 below w. m_eff is trolley + payload for the trolley drive (what
// it moves below the sway frequency; above it only the trolley, and the loop is faster) and the
// payload for the hoist. The force limits are limits.trolley_force and limits.hoist_force.
SpeedLoops SpeedLoopsFor(const Scenario& scenario);

// Integrates the time model with the two speed loops from `start` (their integrators at 0),
// planned_forces[k] held as feedforward on [switch_times[k], switch_times[k + 1]]. Each sample's
// force is the force applied, and clipped says whether the loop asked for more than the limit.
Replay ReplayDrivesFrom(const CraneParameters& crane,
                        const std::array<double, kReplayStates>& start,
                        const std::vector<double>& switch_times,
                        const std::vector<std::array<double, 2>>& planned_forces,
                        const SpeedReferenceAt& reference, const SpeedLoops& loops,
                        const ReplayOptions& options = {});


struct VerifyOptions {
  ReplayOptions replay;
  int polynomial_samples = 200;  // per interval, for the clearance of the collocation states
  int quadrature_steps = 200;    // per interval, for the energy along the collocation states
};

// How far a replay strays from the plan, the plan read as a function of time (the collocation
// polynomials at the x_p where the planned t(x_p) is t). The speeds: largest over the replay's
// samples (the speed loops' errors). The positions: largest over the switch times, against the
// plan's node values (between them the plan's polynomials are only interpolants).
struct PlanDeviation {
  double trolley_speed = 0.0;     // |dx_T/dt - planned| [m/s]
  double rope_speed = 0.0;        // |dl/dt - planned| [m/s]
  double trolley_position = 0.0;  // |x_T - planned| [m], x_T = x_p - l sin(theta)
  double rope = 0.0;              // |l - planned| [m]
  double payload_position = 0.0;  // |x_p - planned| [m]
  double payload_depth = 0.0;     // |y_p - planned| [m]
};

// A replay measured against the target, the stacks and the bounds. SI.
struct ReplayMeasures {
  bool replayed = false;  // ran to the solution's final time
  int steps = 0;
  double final_time = 0.0;
  // End minus target (as the fields of Verification below).
  double end_position_error = 0.0, end_speed_error = 0.0, end_depth_error = 0.0,
         end_depth_rate_error = 0.0, end_rope_error = 0.0, end_rope_rate_error = 0.0,
         end_sway_error = 0.0, end_sway_rate_error = 0.0;
  double clearance = 0.0, clearance_x = 0.0, clearance_t = 0.0;  // min of h - s(x_p) - y_p
  double rope_violation = 0.0, sway_violation = 0.0, min_depth_violation = 0.0;
  // The grid's energy: both drives, the auxiliaries and the DC-bus store's net bus energy
  // (storage_energy; the store keeps its planned schedule in time).
  double energy = 0.0;
  std::array<double, 2> energy_by_drive{};
  // With drives.storage: the store's net bus energy and its lowest and highest state of charge
  // at the replay's samples [J] (0 without a store).
  bool has_storage = false;
  double storage_energy = 0.0, lowest_charge = 0.0, highest_charge = 0.0;
  PlanDeviation deviation;
  bool hits_stack = false;  // clearance < 0
};

// The drive-level replay: what decides `verified`.
struct DriveReplayCheck {
  SpeedLoops loops;
  ReplayMeasures measures;
  std::array<double, 2> force_beyond_plan{};  // max |F - F_plan| over the samples [N]
  std::array<bool, 2> clipped{};              // a loop asked for more than its force limit
  // The rope and minimum-depth bounds hold along the replay, to 1e-3 of their size; the forces
  // keep theirs by construction (clipped). The sway bound is reported only: sway is not fed
  // back, so its excess is the plan's discretization error, not something a drive keeps.
  bool keeps_limits = false;
  std::string failure;  // why the replay did not run, when it did not
};

// How finely a plan's intervals resolve the sway. An input held over a whole sway period
// cannot counter the swing, and the degree-d state polynomials cannot follow it either: the
// collocation then claims a motion (and an energy) the crane does not have. Measured on plans
// that hold (uniform grid, alpha 0.5): the longest interval lasts 0.25 periods in the paper at
// N 100 (0.48 at N 20, 0.34 at N 40), 0.30 in post-panamax-discharge and 0.25 in megamax-load
// at N 100; a 40 t move without an `objective` block (alpha 0.1, N 100) held 387 periods in
// one interval and drew almost no energy for a 10 m lift. One period is the line: twice the
// paper's worst at N 20, three to four times the others.
constexpr double kMaxPeriodsPerInterval = 1.0;

// The plan's worst interval: the most sway periods 2 pi sqrt(l / g) in its time span, with l
// the shorter rope at the interval's two ends (the shorter rope swings faster).
struct PlanResolution {
  int interval = -1;      // -1: not measured
  double duration = 0.0;  // t_{k+1} - t_k [s]
  double rope = 0.0;      // [m]
  double period = 0.0;    // [s]
  double periods() const {
    return period > 0.0 ? duration / period : (duration > 0.0 ? HUGE_VAL : 0.0);
  }
  bool resolved() const { return interval >= 0 && periods() <= kMaxPeriodsPerInterval; }
};

// switch_times t_0..t_N, and ropes[k] = {l at t_k, l at t_k+1} of interval k (N of them).
PlanResolution ResolutionOf(const std::vector<double>& switch_times,
                            const std::vector<std::array<double, 2>>& ropes, double gravity);

// The energy is (1 - alpha) of the objective: the plan's objective must hold when the drives
// carry the plan out. The gap is the change of the energy term, (1 - alpha) |E_drive - E_plan|
// / energy_scale, as a share of the objective's size alpha t_f / time_scale + (1 - alpha)
// |E_plan| / energy_scale (the sum of the terms' sizes: a negative energy may cancel the time
// term). Measured (alpha 0.5, uniform grid): the paper 0.09 % at N 100 (0.34 % at N 20),
// post-panamax-discharge 0.006 %, megamax-load 0.34 %, the 40 t case with its objective block 2.1 %; the 40 t case
// without the block (alpha 0.1) 14 %.
constexpr double kMaxObjectiveGap = 0.05;
double ObjectiveGap(const Scenario& scenario, double final_time, double planned_energy,
                    double replayed_energy);

// What the crane really does with a solution's inputs. Lengths in m, angles in rad, SI.
// `open_loop` replays the planned forces alone; `drive` is the drive-level replay, which decides.
struct Verification {
  // The planned forces integrated in time, without feedback. Its clearance is the min over the
  // continuous replay of h - s(x_p(t)) - y_p(t), with the step profile of the stacks (on an
  // edge the higher one); negative means the payload is inside a stack.
  ReplayMeasures open_loop;
  std::string open_loop_failure;  // why the open-loop replay did not run, when it did not

  // The clearance along the collocation state polynomials, between the grid points too.
  double polynomial_clearance = 0.0;
  double polynomial_clearance_x = 0.0;

  // The grid energy [J], both drives with their losses (max(P, gamma P) for lossless ones)
  // plus the auxiliaries: the solver's epigraph estimate and a fine quadrature along the
  // collocation states (the replays carry their own; energy_by_drive without the auxiliaries).
  double epigraph_energy = 0.0;
  double polynomial_energy = 0.0;
  std::array<double, 2> polynomial_energy_by_drive{};  // trolley, hoist

  // max over collocation points of |dx_p ds/dx - f| per spatial state, in the order
  // t, dx_p, y_p, dy_p, l, dl, theta, dtheta, E_T, E_H; and the largest of them.
  std::array<double, 10> collocation_defect{};
  double max_collocation_defect = 0.0;

  DriveReplayCheck drive;

  PlanResolution resolution;  // of the plan's intervals against the sway period
  // ObjectiveGap() of the drive replay's energy against the plan's (epigraph_energy); 0 when
  // the drive replay did not run.
  double objective_gap = 0.0;

  std::string reason;  // why the solution is not verified; empty when it is

  // The plan resolves the sway, and the drive-level replay ran, cleared every stack, kept the
  // limits and bore out the plan's objective to kMaxObjectiveGap.
  bool verified() const {
    return resolution.resolved() && drive.measures.replayed && !drive.measures.hits_stack &&
           drive.keeps_limits && objective_gap <= kMaxObjectiveGap;
  }
};

// Needs solution.scenario and solution.iterate.x (of the size the scenario's transcription
// has); anything else is reported through replayed = false and reason.
// With `drive_replay`, it also receives the drive replay's samples (the path the crane really
// takes, for the figures): the very replay that decided, not a second run of it. When Verify
// stops before replaying (an invalid scenario, a foreign NLP point), its failure says why.
Verification Verify(const Solution& solution, const VerifyOptions& options = {},
                    Replay* drive_replay = nullptr);

// A few lines for people: mm, mm/s, mrad, mrad/s, J.
std::string VerificationReport(const Verification& verification);

}  // namespace stsopt
