#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/crane_model.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"
#include "util/format.h"
#include "verify/interval_integration.h"

namespace stsopt {
namespace {

using ReplayState = std::array<double, model::kNumTimeStates>;
constexpr double kInf = std::numeric_limits<double>::infinity();
static_assert(kReplayStates == model::kNumTimeStates, "replay state is the time model's state");
static_assert(std::tuple_size<decltype(Verification::collocation_defect)>::value ==
                  model::kNumSpatialStates,
              "one defect per spatial state");

using util::Format;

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

}  // namespace

Replay ReplayInputs(const Scenario& scenario, const std::vector<double>& switch_times,
                    const std::vector<std::array<double, 2>>& inputs,
                    const ReplayOptions& options) {
  std::array<double, kReplayStates> start{};
  start[model::kPosition] = scenario.start.x;
  start[model::kDepth] = start[model::kRope] = scenario.start.depth;
  return ReplayInputsFrom(scenario.crane, start, switch_times, inputs, options);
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
  const transcription::CollocationProblem problem(scenario);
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
      PolynomialClearance(scenario, problem, x, options.polynomial_samples);
  v.polynomial_clearance = polynomial.value;
  v.polynomial_clearance_x = polynomial.x;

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

  // --- The replay ------------------------------------------------------------------------
  std::vector<double> switch_times(intervals + 1);
  std::vector<std::array<double, 2>> inputs(intervals);
  for (int k = 0; k <= intervals; ++k) switch_times[k] = x[layout.state(layout.node(k, 0), kTime)];
  for (int k = 0; k < intervals; ++k) problem.InputsOf(x, k, inputs[k].data());
  const Replay replay = ReplayInputs(scenario, switch_times, inputs, options.replay);
  v.replay_steps = replay.steps;
  if (!replay.completed) {
    v.reason = "the replay failed: " + replay.failure;
    return v;
  }
  v.replayed = true;
  v.final_time = replay.samples.back().t;

  const double* end = replay.samples.back().state;
  v.end_position_error = end[kPosition] - scenario.end.x;
  v.end_speed_error = end[kSpeed];
  v.end_depth_error = end[kDepth] - scenario.end.depth;
  v.end_depth_rate_error = end[kDepthRate];
  v.end_rope_error = end[kRope] - scenario.end.depth;
  v.end_rope_rate_error = end[kRopeRate];
  v.end_sway_error = end[kSway];
  v.end_sway_rate_error = end[kSwayRate];

  const Clearance replayed = ReplayClearance(scenario, replay.samples);
  v.replay_clearance = replayed.value;
  v.replay_clearance_x = replayed.x;
  v.replay_clearance_t = replayed.t;

  const Limits& limits = scenario.limits;
  for (const ReplaySample& sample : replay.samples) {
    const double* q = sample.state;
    v.rope_violation = std::max({v.rope_violation, limits.rope_length.min - q[kRope],
                                 q[kRope] - limits.rope_length.max});
    v.sway_violation = std::max(v.sway_violation, std::fabs(q[kSway]) - limits.sway_angle);
    v.min_depth_violation = std::max(v.min_depth_violation, limits.min_depth - q[kDepth]);
  }

  // The replay energy is a quadrature over the uniform samples, not two more ODE states:
  // max(P, gamma P) has a kink wherever P changes sign, which would make the error controller
  // chase the kinks and let the energy states steer the step size of the dynamics. The samples
  // are hit exactly, so Simpson's rule is fourth order on the smooth parts and second order
  // across a kink, far below the tolerance that matters here (and each interval is integrated
  // with its own inputs, so the power's jumps at the switch times fall on panel ends).
  std::vector<double> values[kNumDrives];
  auto close_interval = [&](int k) {
    if (values[0].size() < 2) return;
    const double spacing = (switch_times[k + 1] - switch_times[k]) / (values[0].size() - 1);
    for (int d = 0; d < kNumDrives; ++d) {
      v.replay_energy_by_drive[d] += Simpson(values[d], spacing);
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
      values[d].push_back(SuppliedPowerOf(scenario, sample.state, inputs[current].data(), d));
  }
  close_interval(current);
  v.replay_energy = v.replay_energy_by_drive[0] + v.replay_energy_by_drive[1];

  v.hits_stack = v.replay_clearance < 0.0;
  if (v.hits_stack) {
    v.reason = Format("the replay hits a stack: %.1f mm inside at x_p = %.4f m (t = %.3f s)",
                      -1e3 * v.replay_clearance, v.replay_clearance_x, v.replay_clearance_t);
  }
  return v;
}

std::string VerificationReport(const Verification& v) {
  std::string r;
  if (!v.replayed) return "Verification        not replayed: " + v.reason + "\n";
  r += Format("Verification        %s (time-domain replay to t = %.4f s, %d steps)\n",
              v.verified() ? "verified" : "NOT verified", v.final_time, v.replay_steps);
  r += Format("  end error         x_p %+.2f mm, speed %+.2f mm/s, depth %+.2f mm, rope %+.2f mm\n",
              1e3 * v.end_position_error, 1e3 * v.end_speed_error, 1e3 * v.end_depth_error,
              1e3 * v.end_rope_error);
  r += Format("                    sway %+.2f mrad, sway rate %+.2f mrad/s, depth rate %+.2f "
              "mm/s, rope rate %+.2f mm/s\n",
              1e3 * v.end_sway_error, 1e3 * v.end_sway_rate_error, 1e3 * v.end_depth_rate_error,
              1e3 * v.end_rope_rate_error);
  r += Format("  clearance         replay %+.2f mm at x_p = %.4f m, collocation polynomial "
              "%+.2f mm at x_p = %.4f m\n",
              1e3 * v.replay_clearance, v.replay_clearance_x, 1e3 * v.polynomial_clearance,
              v.polynomial_clearance_x);
  r += Format("  bound violations  rope %.2f mm, sway %.2f mrad, min depth %.2f mm\n",
              1e3 * v.rope_violation, 1e3 * v.sway_violation, 1e3 * v.min_depth_violation);
  const double overestimate =
      v.polynomial_energy != 0.0 ? 100.0 * (v.epigraph_energy / v.polynomial_energy - 1.0) : 0.0;
  r += Format("  energy            epigraph %.5f J, along the collocation states %.5f J "
              "(epigraph %+.3f %%), replay %.5f J\n",
              v.epigraph_energy, v.polynomial_energy, overestimate, v.replay_energy);
  r += Format("  collocation       largest defect %.2e\n", v.max_collocation_defect);
  if (!v.reason.empty()) r += "  reason            " + v.reason + "\n";
  return r;
}

}  // namespace stsopt
