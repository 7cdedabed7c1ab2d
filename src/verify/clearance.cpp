#include "verify/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/crane_model.h"

namespace stsopt {
namespace {

// Cubic Hermite interpolation of a value known with its rate at both ends of [0, span].
double Hermite(double value_a, double rate_a, double value_b, double rate_b, double span,
               double s) {
  const double u = s / span, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * value_a + (u3 - 2 * u2 + u) * span * rate_a +
         (-2 * u3 + 3 * u2) * value_b + (u3 - u2) * span * rate_b;
}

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

}  // namespace

double LandingAllowance(const Scenario& scenario) {
  return kLandingShare *
         std::max(std::abs(scenario.end.x - scenario.start.x), scenario.rail_height);
}

Clearance ReplayClearance(const Scenario& scenario, const std::vector<ReplaySample>& samples) {
  using namespace model;
  const std::vector<double> edges = StackEdges(scenario);
  const double allowance = LandingAllowance(scenario);
  Clearance worst;
  auto offer = [&](double x_p, double depth, double t) {
    double clearance = scenario.MaxDepthAt(x_p) - depth;
    for (const RestPoint* rest : {&scenario.start, &scenario.end}) {
      // At its set-down height over the surface it is set down on (the box may end a few mm
      // off in x: a chassis or a stack top is flat).
      const bool landing = std::abs(depth - rest->depth) <= allowance &&
                           std::abs(scenario.MaxDepthAt(x_p) - rest->depth) <= allowance;
      if (landing && clearance < 0.0 && clearance >= -allowance) clearance = 0.0;
    }
    worst.Offer(clearance, x_p, t);
  };
  for (size_t i = 0; i < samples.size(); ++i) {
    const ReplaySample& b = samples[i];
    offer(b.state[kPosition], b.state[kDepth], b.t);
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
      offer(edge, depth, a.t + s);
    }
  }
  return worst;
}

Clearance PolynomialClearance(const Scenario& scenario,
                              const transcription::CollocationProblem& problem, const double* x,
                              int samples) {
  const std::vector<double> edges = StackEdges(scenario);
  const std::vector<double>& grid = problem.grid();
  Clearance worst;
  double s[transcription::kNumTimePhaseStates];
  // at_x: the exact x_p where it is known (a stack edge), not the polynomial's rounding of it.
  auto offer = [&](int k, double tau, double at_x = std::numeric_limits<double>::quiet_NaN()) {
    problem.MoveStateAt(x, k, tau, s);
    const double x_p = std::isnan(at_x) ? s[transcription::kTimePosition] : at_x;
    worst.Offer(scenario.MaxDepthAt(x_p) - s[model::kSpatialDepth], x_p, s[model::kTime]);
  };
  for (int k = 0; k < problem.num_move_intervals(); ++k) {
    for (int j = 0; j <= samples; ++j) offer(k, static_cast<double>(j) / samples);
    // A time phase's window has one stack height (phase_plan.h), so only the spatial phase's
    // intervals can hold an edge.
    const auto at = problem.PhaseIntervalOf(k);
    if (at.phase != transcription::CollocationProblem::kSpatialPhase) continue;
    const int i = at.interval;
    for (double edge : edges)
      if (edge > grid[i] && edge < grid[i + 1]) offer(k, (edge - grid[i]) / (grid[i + 1] - grid[i]), edge);
  }
  return worst;
}

}  // namespace stsopt
