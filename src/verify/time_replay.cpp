// The time-domain replays of a plan's inputs and the verification that judges a solution by
// them (stsopt/verify.h).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "model/crane_model.h"
#include "model/drive_losses.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"
#include "transcription/storage_outcome.h"
#include "util/format.h"
#include "util/human_units.h"
#include "verify/clearance.h"
#include "verify/interval_integration.h"
#include "verify/planned_trajectory.h"
#include "verify/replay_measures.h"
#include "verify/simpson.h"

namespace stsopt {
namespace {

using ReplayState = std::array<double, model::kNumTimeStates>;
static_assert(kReplayStates == model::kNumTimeStates, "replay state is the time model's state");
static_assert(std::tuple_size<decltype(Verification::collocation_defect)>::value ==
                  model::kNumSpatialStates,
              "one defect per spatial state");

using util::Format;

// A bound counts as kept along the drive replay up to this share of its own size (0.75 mm of a
// 0.75 m rope limit): the plan rides its bounds, and a tracking error of either sign is then a
// violation of the order of the tracking error.
constexpr double kLimitTolerance = 1e-3;

// The time model with the inputs of the interval being integrated.
struct CraneSystem {
  const CraneParameters* crane;
  const std::vector<std::array<double, 2>>* inputs;
  int interval;
  void SetInterval(int k) { interval = k; }
  void operator()(const ReplayState& x, ReplayState& dxdt, double /*t*/) const {
    model::TimeDynamics(*crane, x.data(), (*inputs)[interval].data(), dxdt.data());
  }
};

std::array<double, kReplayStates> StartAtRest(const Scenario& scenario) {
  std::array<double, kReplayStates> start{};
  start[model::kPosition] = scenario.start.x;
  start[model::kDepth] = start[model::kRope] = scenario.start.depth;
  return start;
}

// Clearance, energy and collocation defects along the collocation polynomials.
void MeasurePolynomials(const transcription::SolverFrame& frame,
                        const transcription::CollocationProblem& problem, const double* x,
                        const VerifyOptions& options, Verification* v) {
  using namespace model;
  const Scenario& scenario = frame.scenario();
  const Clearance polynomial = PolynomialClearance(scenario, problem, x, options.polynomial_samples);
  v->polynomial_clearance = polynomial.value;
  v->polynomial_clearance_x = frame.ToScenario(polynomial.x);

  // In the unit coordinate dt/dtau (h dt/dx in the spatial phase, the duration h in a time
  // phase) is a polynomial, finite at the rest points where dt/dx_p = 1/dx_p is not, so the
  // quadrature never divides by the speed.
  double s[transcription::kNumTimePhaseStates], u[kNumInputs], z[kNumDrives];
  for (int k = 0; k < problem.num_move_intervals(); ++k) {
    problem.MoveInputsOf(x, k, u);
    std::vector<double> values[kNumDrives];
    for (int j = 0; j <= options.quadrature_steps; ++j) {
      const double tau = static_cast<double>(j) / options.quadrature_steps;
      problem.MoveStateAt(x, k, tau, s);
      const PowerBalance balance =
          PowerBalanceAt(scenario, s[kSpatialSpeed], s[kSpatialRope], s[kSpatialRopeRate],
                         s[kSpatialSway], s[kSpatialSwayRate], u[kTrolleyForce], u[kHoistForce]);
      const double time_rate = problem.MoveTimeRate(x, k, tau);
      for (int d = 0; d < kNumDrives; ++d) values[d].push_back(balance.drive_grid[d] * time_rate);
    }
    for (int d = 0; d < kNumDrives; ++d)
      v->polynomial_energy_by_drive[d] += Simpson(values[d], 1.0 / options.quadrature_steps);

    // The residual of the time derivative, ds/dt - f: dx_p ds/dx_p - f in the spatial phase.
    const auto at = problem.PhaseIntervalOf(k);
    const transcription::TimeStages* time_phase = problem.TimePhase(at.phase);
    for (double tau : problem.collocation_points()) {
      double left[transcription::kNumTimePhaseStates], right[kNumSpatialStates];
      problem.MoveStateAt(x, k, tau, s);
      problem.MoveAuxAt(x, k, tau, z);
      if (time_phase != nullptr) {
        time_phase->StateRateAt(x, at.interval, tau, left);
      } else {
        double slope[kNumSpatialStates];
        problem.StateSlopeAt(x, at.interval, tau, slope);
        SpatialLeftSide(s[kSpatialSpeed], slope, left);
      }
      SpatialRightSide(scenario.crane, s, u, z, right);
      for (int i = 0; i < kNumSpatialStates; ++i)
        v->collocation_defect[i] = std::max(v->collocation_defect[i], std::fabs(left[i] - right[i]));
    }
  }
  v->polynomial_energy = v->polynomial_energy_by_drive[0] + v->polynomial_energy_by_drive[1] +
                         scenario.drives.auxiliary_power * problem.FinalTime(x) +
                         transcription::StorageOf(problem, x).energy;
  v->max_collocation_defect =
      *std::max_element(v->collocation_defect.begin(), v->collocation_defect.end());
}

// Why the drive replay does not verify the plan (empty when it does); sets drive->keeps_limits.
std::string DriveReplayVerdict(const Limits& limits, DriveReplayCheck* drive) {
  const ReplayMeasures& m = drive->measures;
  const double rope_tolerance = kLimitTolerance * limits.rope_length.max;
  const double depth_tolerance = kLimitTolerance * limits.min_depth;
  // The sway bound is reported, not decided on: nothing feeds the sway back, so its excess
  // measures the plan's discretization, as the end sway does (README, Verification).
  drive->keeps_limits = m.rope_violation <= rope_tolerance &&
                        m.min_depth_violation <= depth_tolerance;
  if (m.hits_stack) {
    return Format("the drive replay hits a stack: %.1f mm inside at x_p = %.4f m (t = %.3f s)",
                  -1e3 * m.clearance, m.clearance_x, m.clearance_t);
  }
  if (drive->keeps_limits) return "";
  std::vector<std::string> broken;
  if (m.rope_violation > rope_tolerance)
    broken.push_back(Format("limits.rope_length by %.1f mm", 1e3 * m.rope_violation));
  if (m.min_depth_violation > depth_tolerance)
    broken.push_back(Format("limits.min_depth by %.1f mm", 1e3 * m.min_depth_violation));
  std::string list;
  for (const std::string& item : broken) list += (list.empty() ? "" : ", ") + item;
  return "the drive replay breaks " + list;
}

// The plan's resolution: each interval's rope at its two switch times.
PlanResolution ResolutionOfPlan(const Scenario& scenario, const PlannedTrajectory& plan) {
  const std::vector<double>& times = plan.switch_times();
  std::vector<std::array<double, 2>> ropes(plan.forces().size());
  for (size_t k = 0; k < ropes.size(); ++k) {
    const int interval = static_cast<int>(k);
    ropes[k] = {plan.StateAt(interval, times[k])[model::kRope],
                plan.StateAt(interval, times[k + 1])[model::kRope]};
  }
  return ResolutionOf(times, ropes, scenario.crane.gravity);
}

std::string UnderResolvedReason(const PlanResolution& r) {
  return Format("the plan is under-resolved: interval %d lasts %.4g s, %.3g sway periods "
                "(2 pi sqrt(l/g) = %.4g s at l = %.4g m; at most %g resolves the sway), so the "
                "collocation does not follow the crane; more intervals, or an `objective` block "
                "that makes the move shorter, resolve it",
                r.interval, r.duration, r.periods(), r.period, r.rope, kMaxPeriodsPerInterval);
}

std::string ObjectiveGapReason(double gap, double planned, double replayed) {
  const util::Unit unit = util::EnergyUnitFor(std::max(std::fabs(planned), std::fabs(replayed)));
  return Format("the drive replay's energy, %s against %s planned, changes the objective by "
                "%.3g %% (at most %g %%)",
                util::FormatIn(replayed, unit).c_str(), util::FormatIn(planned, unit).c_str(),
                100.0 * gap, 100.0 * kMaxObjectiveGap);
}

// "a; b" of the reasons that apply, in the order given.
std::string Joined(const std::vector<std::string>& reasons) {
  std::string joined;
  for (const std::string& reason : reasons)
    if (!reason.empty()) joined += (joined.empty() ? "" : "; ") + reason;
  return joined;
}

}  // namespace

Replay ReplayInputs(const Scenario& scenario, const std::vector<double>& switch_times,
                    const std::vector<std::array<double, 2>>& inputs,
                    const ReplayOptions& options) {
  return ReplayInputsFrom(scenario.crane, StartAtRest(scenario), switch_times, inputs, options);
}

Replay ReplayInputsFrom(const CraneParameters& crane,
                        const std::array<double, kReplayStates>& start,
                        const std::vector<double>& switch_times,
                        const std::vector<std::array<double, 2>>& inputs,
                        const ReplayOptions& options) {
  Replay replay;
  if (!CheckReplaySetup(switch_times, inputs.size(), options, &replay)) return replay;
  ReplayState state = start;
  CraneSystem system{&crane, &inputs, 0};
  auto record = [&](double t, int interval, bool on_grid) {
    ReplaySample sample;
    sample.t = t;
    std::copy(state.begin(), state.end(), sample.state);
    sample.interval = interval;
    sample.on_uniform_grid = on_grid;
    sample.force[0] = inputs[interval][0];
    sample.force[1] = inputs[interval][1];
    replay.samples.push_back(sample);
  };
  IntegrateIntervals(system, &state, switch_times, options, &replay, record);
  return replay;
}

namespace {

Verification VerifyKeepingTheDriveReplay(const Solution& solution, const VerifyOptions& options,
                                         Replay* driven_out) {
  Verification v;
  const Scenario& scenario = solution.scenario;
  v.epigraph_energy = solution.energy_total();
  std::string error;
  if (!scenario.IsValid(&error)) {
    v.reason = "invalid scenario: " + error;
    return v;
  }
  if (options.polynomial_samples < 1 || options.quadrature_steps < 1) {
    v.reason = "verify options: need polynomial_samples >= 1 and quadrature_steps >= 1";
    return v;
  }
  // The NLP point is the solver's (a point payload moving in +x, solver_frame.h); the replay
  // runs the scenario's own move with its F_T, and clears the stacks with the footprint.
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  if (static_cast<int>(solution.iterate.x.size()) != problem.num_variables()) {
    v.reason = Format("the solution holds %zu NLP variables, its scenario's transcription has %d",
                      solution.iterate.x.size(), problem.num_variables());
    return v;
  }
  const double* x = solution.iterate.x.data();
  MeasurePolynomials(frame, problem, x, options, &v);

  const PlannedTrajectory plan(frame, problem, x);
  v.resolution = ResolutionOfPlan(scenario, plan);
  // The root cause first: an under-resolved plan is what the replay then strays from.
  const std::string resolution_reason =
      v.resolution.resolved() ? "" : UnderResolvedReason(v.resolution);
  const Replay open_loop = ReplayInputs(scenario, plan.switch_times(), plan.forces(),
                                        options.replay);
  if (open_loop.completed) {
    v.open_loop = MeasureReplay(scenario, plan, open_loop);
  } else {
    v.open_loop.steps = open_loop.steps;
    v.open_loop_failure = open_loop.failure;
  }

  DriveReplayCheck& drive = v.drive;
  drive.loops = SpeedLoopsFor(scenario);
  const SpeedReferenceAt reference = [&plan](int k, double t) { return plan.SpeedsAt(k, t); };
  Replay& driven = *driven_out;
  driven = ReplayDrivesFrom(scenario.crane, StartAtRest(scenario), plan.switch_times(),
                            plan.forces(), reference, drive.loops, options.replay);
  if (!driven.completed) {
    drive.failure = driven.failure;
    v.reason = Joined({resolution_reason, "the drive replay failed: " + driven.failure});
    return v;
  }
  drive.measures = MeasureReplay(scenario, plan, driven);
  for (const ReplaySample& sample : driven.samples) {
    for (int d = 0; d < model::kNumDrives; ++d) {
      const double beyond = std::fabs(sample.force[d] - plan.forces()[sample.interval][d]);
      drive.force_beyond_plan[d] = std::max(drive.force_beyond_plan[d], beyond);
      drive.clipped[d] = drive.clipped[d] || sample.clipped[d];
    }
  }
  v.objective_gap = ObjectiveGap(scenario, solution.final_time, v.epigraph_energy,
                                 drive.measures.energy);
  v.reason = Joined({resolution_reason, DriveReplayVerdict(scenario.limits, &drive),
                     v.objective_gap <= kMaxObjectiveGap
                         ? ""
                         : ObjectiveGapReason(v.objective_gap, v.epigraph_energy,
                                              drive.measures.energy)});
  return v;
}

}  // namespace

Verification Verify(const Solution& solution, const VerifyOptions& options,
                    Replay* drive_replay) {
  Replay driven;
  Verification v = VerifyKeepingTheDriveReplay(solution, options, &driven);
  if (!driven.completed && driven.failure.empty() && driven.samples.empty())
    driven.failure = v.reason;  // stopped before the replay: say why there is none
  if (drive_replay != nullptr) *drive_replay = std::move(driven);
  return v;
}

}  // namespace stsopt
