#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/crane_model.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"
#include "util/format.h"
#include "verify/interval_integration.h"
#include "verify/planned_trajectory.h"

namespace stsopt {
namespace {

using ReplayState = std::array<double, model::kNumTimeStates>;
constexpr double kInf = std::numeric_limits<double>::infinity();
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

double SuppliedPowerOf(const Scenario& scenario, const double* time_state, const double* inputs,
                       int drive) {
  using namespace model;
  const double* x = time_state;
  if (drive == kTrolleyDrive) {
    const double p = TrolleyPower(x[kSpeed], x[kRope], x[kRopeRate], x[kSway], x[kSwayRate],
                                  inputs[kTrolleyForce]);
    return SuppliedPower(p, scenario.regeneration.trolley);
  }
  return SuppliedPower(HoistPower(x[kRopeRate], inputs[kHoistForce]), scenario.regeneration.hoist);
}

// Composite Simpson on equally spaced values; a trapezoid closes an odd panel count.
double Simpson(const std::vector<double>& f, double spacing) {
  const int panels = static_cast<int>(f.size()) - 1;
  if (panels < 1) return 0.0;
  const int paired = panels - panels % 2;
  double sum = 0.0;
  for (int i = 0; i < paired; i += 2) sum += f[i] + 4.0 * f[i + 1] + f[i + 2];
  double integral = sum * spacing / 3.0;
  if (paired < panels) integral += 0.5 * spacing * (f[panels - 1] + f[panels]);
  return integral;
}

// Cubic Hermite interpolation of a value known with its rate at both ends of [0, span].
double Hermite(double value_a, double rate_a, double value_b, double rate_b, double span,
               double s) {
  const double u = s / span, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * value_a + (u3 - 2 * u2 + u) * span * rate_a +
         (-2 * u3 + 3 * u2) * value_b + (u3 - u2) * span * rate_b;
}

struct Clearance {
  double value = kInf, x = 0.0, t = 0.0;
  void Offer(double candidate, double at_x, double at_t) {
    if (candidate < value) {
      value = candidate;
      x = at_x;
      t = at_t;
    }
  }
};

// The x positions where the stack profile steps, sorted and without repeats.
std::vector<double> StackEdges(const Scenario& scenario) {
  std::vector<double> edges;
  for (const Stack& stack : scenario.stacks) {
    edges.push_back(stack.from);
    edges.push_back(stack.to);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Clearance at every sample, and exactly where the payload crosses a stack edge between two
// samples: the profile steps there, and on the edge itself the higher stack counts, so the
// worst point can fall between samples however dense they are.
Clearance ReplayClearance(const Scenario& scenario, const std::vector<ReplaySample>& samples) {
  using namespace model;
  const std::vector<double> edges = StackEdges(scenario);
  Clearance worst;
  for (size_t i = 0; i < samples.size(); ++i) {
    const ReplaySample& b = samples[i];
    worst.Offer(scenario.MaxDepthAt(b.state[kPosition]) - b.state[kDepth], b.state[kPosition],
                b.t);
    if (i == 0) continue;
    const ReplaySample& a = samples[i - 1];
    const double span = b.t - a.t;
    if (!(span > 0.0)) continue;
    auto position = [&](double s) {
      return Hermite(a.state[kPosition], a.state[kSpeed], b.state[kPosition], b.state[kSpeed],
                     span, s);
    };
    for (double edge : edges) {
      const double side_a = a.state[kPosition] - edge, side_b = b.state[kPosition] - edge;
      if (!(side_a * side_b < 0.0)) continue;
      double lo = 0.0, hi = span;  // bisection keeps the sign change inside [lo, hi]
      for (int iteration = 0; iteration < 60; ++iteration) {
        const double mid = 0.5 * (lo + hi);
        ((position(mid) - edge) * side_a > 0.0 ? lo : hi) = mid;
      }
      const double s = 0.5 * (lo + hi);
      const double depth =
          Hermite(a.state[kDepth], a.state[kDepthRate], b.state[kDepth], b.state[kDepthRate],
                  span, s);
      worst.Offer(scenario.MaxDepthAt(edge) - depth, edge, a.t + s);
    }
  }
  return worst;
}

// Samples the state polynomial of every interval densely, and exactly at every stack edge
// inside an interval.
Clearance PolynomialClearance(const Scenario& scenario,
                              const transcription::CollocationProblem& problem, const double* x,
                              int samples) {
  const std::vector<double> edges = StackEdges(scenario);
  const std::vector<double>& grid = problem.grid();
  Clearance worst;
  double s[model::kNumSpatialStates];
  auto offer = [&](int k, double tau, double x_p) {
    problem.StateAt(x, k, tau, s);
    worst.Offer(scenario.MaxDepthAt(x_p) - s[model::kSpatialDepth], x_p, s[model::kTime]);
  };
  for (int k = 0; k < problem.layout().intervals(); ++k) {
    const double h = grid[k + 1] - grid[k];
    for (int j = 0; j <= samples; ++j) {
      const double tau = static_cast<double>(j) / samples;
      offer(k, tau, j == samples ? grid[k + 1] : grid[k] + h * tau);
    }
    for (double edge : edges)
      if (edge > grid[k] && edge < grid[k + 1]) offer(k, (edge - grid[k]) / h, edge);
  }
  return worst;
}


std::array<double, kReplayStates> StartAtRest(const Scenario& scenario) {
  std::array<double, kReplayStates> start{};
  start[model::kPosition] = scenario.start.x;
  start[model::kDepth] = start[model::kRope] = scenario.start.depth;
  return start;
}

// End errors, clearance, bound violations, energy and the deviation from the plan of a
// completed replay.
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
  m.energy = m.energy_by_drive[0] + m.energy_by_drive[1];
  return m;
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

Verification Verify(const Solution& solution, const VerifyOptions& options) {
  using namespace model;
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
  const transcription::VariableLayout& layout = problem.layout();
  const std::vector<double>& grid = problem.grid();
  const int intervals = layout.intervals();
  const double gamma[kNumDrives] = {scenario.regeneration.trolley, scenario.regeneration.hoist};

  // --- Along the collocation polynomials -------------------------------------------------
  const Clearance polynomial =
      PolynomialClearance(frame.scenario(), problem, x, options.polynomial_samples);
  v.polynomial_clearance = polynomial.value;
  v.polynomial_clearance_x = frame.ToScenario(polynomial.x);

  // In the unit coordinate dt/dtau = h dt/dx is a polynomial, finite at the rest points where
  // dt/dx_p = 1/dx_p is not, so the quadrature never divides by the speed.
  double s[kNumSpatialStates], slope[kNumSpatialStates], u[kNumInputs], z[kNumDrives];
  for (int k = 0; k < intervals; ++k) {
    const double h = grid[k + 1] - grid[k];
    problem.InputsOf(x, k, u);
    std::vector<double> values[kNumDrives];
    for (int j = 0; j <= options.quadrature_steps; ++j) {
      const double tau = static_cast<double>(j) / options.quadrature_steps;
      double power[kNumDrives];
      problem.StateAt(x, k, tau, s);
      problem.StateSlopeAt(x, k, tau, slope);
      SpatialPowers(s, u, power);
      for (int d = 0; d < kNumDrives; ++d)
        values[d].push_back(SuppliedPower(power[d], gamma[d]) * h * slope[kTime]);
    }
    for (int d = 0; d < kNumDrives; ++d)
      v.polynomial_energy_by_drive[d] += Simpson(values[d], 1.0 / options.quadrature_steps);

    for (double tau : problem.collocation_points()) {
      double left[kNumSpatialStates], right[kNumSpatialStates];
      problem.StateAt(x, k, tau, s);
      problem.StateSlopeAt(x, k, tau, slope);
      problem.AuxAt(x, k, tau, z);
      SpatialLeftSide(s[kSpatialSpeed], slope, left);
      SpatialRightSide(scenario.crane, s, u, z, right);
      for (int i = 0; i < kNumSpatialStates; ++i)
        v.collocation_defect[i] = std::max(v.collocation_defect[i], std::fabs(left[i] - right[i]));
    }
  }
  v.polynomial_energy = v.polynomial_energy_by_drive[0] + v.polynomial_energy_by_drive[1];
  v.max_collocation_defect =
      *std::max_element(v.collocation_defect.begin(), v.collocation_defect.end());

  // --- The replays ----------------------------------------------------------------------
  const PlannedTrajectory plan(frame, problem, x);
  const Replay open_loop = ReplayInputs(scenario, plan.switch_times(), plan.forces(),
                                        options.replay);
  v.replay_steps = open_loop.steps;
  if (!open_loop.completed) v.open_loop_failure = open_loop.failure;
  if (open_loop.completed) {
    const ReplayMeasures m = MeasureReplay(scenario, plan, open_loop);
    v.replayed = true;
    v.final_time = m.final_time;
    v.end_position_error = m.end_position_error;
    v.end_speed_error = m.end_speed_error;
    v.end_depth_error = m.end_depth_error;
    v.end_depth_rate_error = m.end_depth_rate_error;
    v.end_rope_error = m.end_rope_error;
    v.end_rope_rate_error = m.end_rope_rate_error;
    v.end_sway_error = m.end_sway_error;
    v.end_sway_rate_error = m.end_sway_rate_error;
    v.replay_clearance = m.clearance;
    v.replay_clearance_x = m.clearance_x;
    v.replay_clearance_t = m.clearance_t;
    v.rope_violation = m.rope_violation;
    v.sway_violation = m.sway_violation;
    v.min_depth_violation = m.min_depth_violation;
    v.replay_energy = m.energy;
    v.replay_energy_by_drive = m.energy_by_drive;
    v.open_loop_deviation = m.deviation;
    v.hits_stack = m.hits_stack;
  }

  DriveReplayCheck& drive = v.drive;
  drive.loops = SpeedLoopsFor(scenario);
  const SpeedReferenceAt reference = [&plan](int k, double t) { return plan.SpeedsAt(k, t); };
  const Replay driven = ReplayDrivesFrom(scenario.crane, StartAtRest(scenario),
                                         plan.switch_times(), plan.forces(), reference,
                                         drive.loops, options.replay);
  if (!driven.completed) {
    drive.failure = driven.failure;
    v.reason = "the drive replay failed: " + driven.failure;
    return v;
  }
  drive.measures = MeasureReplay(scenario, plan, driven);
  for (const ReplaySample& sample : driven.samples) {
    for (int d = 0; d < kNumDrives; ++d) {
      const double beyond = std::fabs(sample.force[d] - plan.forces()[sample.interval][d]);
      drive.force_beyond_plan[d] = std::max(drive.force_beyond_plan[d], beyond);
      drive.clipped[d] = drive.clipped[d] || sample.clipped[d];
    }
  }
  const ReplayMeasures& m = drive.measures;
  const Limits& limits = scenario.limits;
  const double rope_tolerance = kLimitTolerance * limits.rope_length.max;
  const double depth_tolerance = kLimitTolerance * limits.min_depth;
  // The sway bound is reported, not decided on: nothing feeds the sway back, so its excess
  // measures the plan's discretization, as the end sway does (README, Verification).
  drive.keeps_limits = m.rope_violation <= rope_tolerance &&
                       m.min_depth_violation <= depth_tolerance;
  if (m.hits_stack) {
    v.reason = Format("the drive replay hits a stack: %.1f mm inside at x_p = %.4f m "
                      "(t = %.3f s)", -1e3 * m.clearance, m.clearance_x, m.clearance_t);
  } else if (!drive.keeps_limits) {
    std::vector<std::string> broken;
    if (m.rope_violation > rope_tolerance)
      broken.push_back(Format("limits.rope_length by %.1f mm", 1e3 * m.rope_violation));
    if (m.min_depth_violation > depth_tolerance)
      broken.push_back(Format("limits.min_depth by %.1f mm", 1e3 * m.min_depth_violation));
    std::string list;
    for (const std::string& item : broken) list += (list.empty() ? "" : ", ") + item;
    v.reason = "the drive replay breaks " + list;
  }
  return v;
}

namespace {

std::string EndErrorLines(const ReplayMeasures& m) {
  return Format("    end error       x_p %+.2f mm, speed %+.2f mm/s, depth %+.2f mm, rope %+.2f "
                "mm\n"
                "                    sway %+.2f mrad, sway rate %+.2f mrad/s, depth rate %+.2f "
                "mm/s, rope rate %+.2f mm/s\n",
                1e3 * m.end_position_error, 1e3 * m.end_speed_error, 1e3 * m.end_depth_error,
                1e3 * m.end_rope_error, 1e3 * m.end_sway_error, 1e3 * m.end_sway_rate_error,
                1e3 * m.end_depth_rate_error, 1e3 * m.end_rope_rate_error);
}

std::string ReplayLines(const ReplayMeasures& m) {
  const PlanDeviation& d = m.deviation;
  return EndErrorLines(m) +
         Format("    clearance       %+.2f mm at x_p = %.4f m (t = %.3f s)\n", 1e3 * m.clearance,
                m.clearance_x, m.clearance_t) +
         Format("    off the plan    trolley speed %.2f mm/s, rope speed %.2f mm/s, trolley "
                "%.2f mm, rope %.2f mm, payload x_p %.2f mm, depth %.2f mm\n",
                1e3 * d.trolley_speed, 1e3 * d.rope_speed, 1e3 * d.trolley_position,
                1e3 * d.rope, 1e3 * d.payload_position, 1e3 * d.payload_depth) +
         Format("    bound violation rope %.2f mm, sway %.2f mrad, min depth %.2f mm\n",
                1e3 * m.rope_violation, 1e3 * m.sway_violation, 1e3 * m.min_depth_violation);
}

// The same measures from the flat open-loop fields of a Verification.
ReplayMeasures OpenLoopMeasures(const Verification& v) {
  ReplayMeasures m;
  m.end_position_error = v.end_position_error;
  m.end_speed_error = v.end_speed_error;
  m.end_depth_error = v.end_depth_error;
  m.end_depth_rate_error = v.end_depth_rate_error;
  m.end_rope_error = v.end_rope_error;
  m.end_rope_rate_error = v.end_rope_rate_error;
  m.end_sway_error = v.end_sway_error;
  m.end_sway_rate_error = v.end_sway_rate_error;
  m.clearance = v.replay_clearance;
  m.clearance_x = v.replay_clearance_x;
  m.clearance_t = v.replay_clearance_t;
  m.rope_violation = v.rope_violation;
  m.sway_violation = v.sway_violation;
  m.min_depth_violation = v.min_depth_violation;
  m.deviation = v.open_loop_deviation;
  return m;
}

}  // namespace

std::string VerificationReport(const Verification& v) {
  std::string r;
  const DriveReplayCheck& drive = v.drive;
  const ReplayMeasures& m = drive.measures;
  if (!m.replayed && !v.replayed) return "Verification        not replayed: " + v.reason + "\n";
  r += Format("Verification        %s (decided by the drive replay)\n",
              v.verified() ? "verified" : "NOT verified");
  if (m.replayed) {
    r += Format("  drive replay      speed loops %.3g rad/s, to t = %.4f s, %d steps, clearance "
                "%+.2f mm\n",
                drive.loops.bandwidth, m.final_time, m.steps, 1e3 * m.clearance);
    r += ReplayLines(m);
    r += Format("    force           beyond the plan: trolley %.4g N%s, hoist %.4g N%s\n",
                drive.force_beyond_plan[0], drive.clipped[0] ? " (clipped at its limit)" : "",
                drive.force_beyond_plan[1], drive.clipped[1] ? " (clipped at its limit)" : "");
    r += Format("    energy          %.5f J\n", m.energy);
  } else {
    r += "  drive replay      not run: " + (drive.failure.empty() ? v.reason : drive.failure) +
         "\n";
  }
  if (v.replayed) {
    r += Format("  open-loop replay  planned forces alone, to t = %.4f s, %d steps, clearance "
                "%+.2f mm%s\n",
                v.final_time, v.replay_steps, 1e3 * v.replay_clearance,
                v.hits_stack ? " (hits a stack)" : "");
    r += ReplayLines(OpenLoopMeasures(v));
    r += Format("    energy          %.5f J\n", v.replay_energy);
  } else {
    r += "  open-loop replay  did not run: " + v.open_loop_failure + "\n";
  }
  const double overestimate =
      v.polynomial_energy != 0.0 ? 100.0 * (v.epigraph_energy / v.polynomial_energy - 1.0) : 0.0;
  r += Format("  collocation       polynomial clearance %+.2f mm at x_p = %.4f m, largest "
              "defect %.2e\n",
              1e3 * v.polynomial_clearance, v.polynomial_clearance_x, v.max_collocation_defect);
  r += Format("  energy            epigraph %.5f J, along the collocation states %.5f J "
              "(epigraph %+.3f %%)\n",
              v.epigraph_energy, v.polynomial_energy, overestimate);
  if (!v.reason.empty()) r += "  reason            " + v.reason + "\n";
  return r;
}

}  // namespace stsopt
