// The paper scenario end to end: convergence, every bound at every point and between them,
// lower bounds on time and energy derived from the model alone, the time/energy trade-off, and
// the epigraph energy against the energy recomputed from the powers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "model/crane_model.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"

namespace stsopt {
namespace {

constexpr double kBoundTolerance = 1e-6;

class PaperSolve : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (double alpha : {0.99, 0.5, 0.01}) {
      Scenario scenario = PaperScenario(kSpatialPhases);
      scenario.alpha = alpha;
      solutions_[alpha] = Solve(scenario, SolveOptions{});
    }
  }
  static const Solution& At(double alpha) { return solutions_.at(alpha); }
  static std::map<double, Solution> solutions_;
};
std::map<double, Solution> PaperSolve::solutions_;

TEST_F(PaperSolve, ConvergesAtEveryAlpha) {
  for (const auto& [alpha, solution] : solutions_) {
    EXPECT_TRUE(solution.summary.converged()) << "alpha " << alpha << ": "
                                              << solution.summary.FullReport();
    EXPECT_EQ(solution.summary.solver_status, "Solve_Succeeded");
    EXPECT_GT(solution.summary.iterations, 0);
    EXPECT_FALSE(solution.trajectory.empty());
  }
}

TEST_F(PaperSolve, MatchesTheRegressionValueAtAlphaHalf) {
  // Not an independent number: the program's own optimum on main 037101e (README, "The built-in
  // paper scenario"), kept so that a change of the result cannot go unnoticed. The scenario's
  // rail and stacks are ours, so the paper has no number to compare with; the independent
  // checks are the bounds below and the replay.
  const Solution& s = At(0.5);
  EXPECT_NEAR(s.summary.objective, 1.4738862, 1e-6);
  EXPECT_NEAR(s.final_time, 2.753, 1e-3);
  EXPECT_NEAR(s.energy_total(), 0.1947, 1e-3);
  EXPECT_NEAR(s.summary.objective, 0.5 * s.final_time + 0.5 * s.energy_total(), 1e-9);
}

// Lower bounds from the model and the limits alone, derived without any solve:
// - Time. Trolley and payload change their horizontal momentum only by F_T:
//   m1 x_T'' + m2 x_p'' = F_T. At both rest points theta = 0, so their centre of mass goes from
//   start.x to end.x from rest to rest with |x_cm''| <= F_max / (m1 + m2); bang-bang gives
//   T >= 2 sqrt(L (m1 + m2) / F_max).
// - Energy, with the same gamma for both drives and equal start and end depths. The net work
//   of the drives is the change of mechanical energy, 0, so E = sum_d (int P_d+ - gamma int
//   P_d-) = (1 - gamma) sum_d int P_d+. The positive work is at least the largest mechanical
//   energy gained on the way, at least lifting the payload to h - s_max over the highest stack:
//   E >= (1 - gamma) m2 g (start.depth - (h - s_max)).
struct LowerBounds {
  double time, energy;
};

LowerBounds IndependentLowerBounds(const Scenario& sc) {
  const double length = sc.end.x - sc.start.x;
  const double mass = sc.crane.trolley_mass + sc.crane.payload_mass;
  const double force = std::max(-sc.limits.trolley_force.min, sc.limits.trolley_force.max);
  double highest = 0.0;
  for (const Stack& stack : sc.stacks) highest = std::max(highest, stack.height);
  const double lift = sc.start.depth - (sc.rail_height - highest);
  return {2.0 * std::sqrt(length * mass / force),
          (1.0 - sc.regeneration.trolley) * sc.crane.payload_mass * sc.crane.gravity * lift};
}

TEST_F(PaperSolve, RespectsTheIndependentLowerBoundsAndComesCloseAtEachEnd) {
  const Scenario& sc = At(0.5).scenario;
  ASSERT_EQ(sc.regeneration.trolley, sc.regeneration.hoist);
  ASSERT_EQ(sc.start.depth, sc.end.depth);
  const LowerBounds bound = IndependentLowerBounds(sc);
  EXPECT_NEAR(bound.time, 2.683282, 1e-6);   // 2 sqrt(1.8)
  EXPECT_NEAR(bound.energy, 0.117720, 1e-6);  // 0.2 * 0.6 * 9.81 * 0.1
  for (const auto& [alpha, solution] : solutions_) {
    SCOPED_TRACE(::testing::Message() << "alpha " << alpha);
    EXPECT_GE(solution.final_time, bound.time);
    EXPECT_GE(solution.energy_total(), bound.energy);
    EXPECT_GE(solution.summary.objective,
              alpha * bound.time + (1.0 - alpha) * bound.energy);
  }
  // The ends of the front approach their bound: the fast end is nearly bang-bang (the sway
  // limit keeps it off), the cheap end lifts little more than it must. Measured: 1.5 % above
  // the time bound at alpha 0.99, 13.3 % above the energy bound at alpha 0.01.
  EXPECT_LT(At(0.99).final_time, 1.025 * bound.time);
  EXPECT_LT(At(0.01).energy_total(), 1.2 * bound.energy);
}

TEST_F(PaperSolve, EveryBoundHoldsAtEveryPoint) {
  for (const auto& [alpha, solution] : solutions_) {
    const Scenario& sc = solution.scenario;
    const Limits& lim = sc.limits;
    for (const TrajectoryPoint& p : solution.trajectory) {
      SCOPED_TRACE(::testing::Message() << "alpha " << alpha << " x_p " << p.x_p);
      EXPECT_GE(p.t, -kBoundTolerance);
      EXPECT_GE(p.dx_p, -kBoundTolerance);
      EXPECT_GE(p.y_p, lim.min_depth - kBoundTolerance);
      EXPECT_LE(p.y_p, sc.rail_height - sc.StackHeightAt(p.x_p) + kBoundTolerance);
      EXPECT_GE(p.clearance, -kBoundTolerance);
      EXPECT_GE(p.l, lim.rope_length.min - kBoundTolerance);
      EXPECT_LE(p.l, lim.rope_length.max + kBoundTolerance);
      EXPECT_LE(std::fabs(p.theta), lim.sway_angle + kBoundTolerance);
      EXPECT_GE(p.F_T, lim.trolley_force.min - kBoundTolerance);
      EXPECT_LE(p.F_T, lim.trolley_force.max + kBoundTolerance);
      EXPECT_GE(p.F_H, lim.hoist_force.min - kBoundTolerance);
      EXPECT_LE(p.F_H, lim.hoist_force.max + kBoundTolerance);
      // The epigraph variables bound both the consumed and the regenerated power.
      EXPECT_GE(p.z_T, p.P_T - kBoundTolerance);
      EXPECT_GE(p.z_T, sc.regeneration.trolley * p.P_T - kBoundTolerance);
      EXPECT_GE(p.z_H, p.P_H - kBoundTolerance);
      EXPECT_GE(p.z_H, sc.regeneration.hoist * p.P_H - kBoundTolerance);
    }
  }
}

// Between the points the NLP constrains: the state polynomials sampled densely in every
// interval against the stacks' step profile and the limits, and the epigraph z against
// max(P, gamma P), which is imposed only at the interval ends and collocation points.
TEST_F(PaperSolve, EveryBoundHoldsBetweenThePoints) {
  constexpr int kSamples = 64;  // per interval
  for (const auto& [alpha, solution] : solutions_) {
    SCOPED_TRACE(::testing::Message() << "alpha " << alpha);
    const Scenario& sc = solution.scenario;
    const Limits& lim = sc.limits;
    const transcription::CollocationProblem problem(sc);
    const double* x = solution.iterate.x.data();
    const double gamma[2] = {sc.regeneration.trolley, sc.regeneration.hoist};
    double worst_clearance = 1e300, worst_epigraph_gap = -1e300, largest_power = 0.0;
    for (int k = 0; k < problem.layout().intervals(); ++k) {
      const double from = problem.grid()[k], to = problem.grid()[k + 1];
      for (int j = 0; j <= kSamples; ++j) {
        const double tau = static_cast<double>(j) / kSamples;
        const double x_p = j == kSamples ? to : from + (to - from) * tau;
        double st[model::kNumSpatialStates], u[2], z[2], power[2];
        problem.StateAt(x, k, tau, st);
        problem.InputsOf(x, k, u);
        problem.AuxAt(x, k, tau, z);
        model::SpatialPowers(st, u, power);
        worst_clearance = std::min(worst_clearance, sc.MaxDepthAt(x_p) - st[model::kSpatialDepth]);
        EXPECT_GE(st[model::kTime], -kBoundTolerance) << "x_p " << x_p;
        EXPECT_GE(st[model::kSpatialSpeed], -kBoundTolerance) << "x_p " << x_p;
        EXPECT_GE(st[model::kSpatialDepth], lim.min_depth - kBoundTolerance) << "x_p " << x_p;
        EXPECT_GE(st[model::kSpatialRope], lim.rope_length.min - kBoundTolerance);
        EXPECT_LE(st[model::kSpatialRope], lim.rope_length.max + kBoundTolerance);
        EXPECT_LE(std::fabs(st[model::kSpatialSway]), lim.sway_angle + kBoundTolerance);
        for (int d = 0; d < 2; ++d) {
          worst_epigraph_gap =
              std::max(worst_epigraph_gap, model::SuppliedPower(power[d], gamma[d]) - z[d]);
          largest_power = std::max(largest_power, std::fabs(power[d]));
        }
      }
    }
    // With d = 1 the depth is a straight line between grid points that lie on every stack
    // edge, so it clears the step profile everywhere, not only at the points.
    EXPECT_GE(worst_clearance, -kBoundTolerance);
    // z is linear, P is not: between the three points per interval where z >= max(P, gamma P)
    // is imposed, the power may exceed z. It does, but barely: measured at most 6.3e-6 W
    // (alpha 0.01; 4.1e-7 W at 0.5, 3.3e-6 W at 0.99) against powers up to 5.3-6.9 W, i.e.
    // 1.2e-6 of the largest power. Bound: 1e-5 of it.
    EXPECT_LE(worst_epigraph_gap, 1e-5 * largest_power);
    EXPECT_GT(largest_power, 1.0);
  }
}

TEST_F(PaperSolve, StartsAndEndsAtRest) {
  for (const auto& [alpha, solution] : solutions_) {
    const TrajectoryPoint& a = solution.trajectory.front();
    const TrajectoryPoint& b = solution.trajectory.back();
    const Scenario& sc = solution.scenario;
    EXPECT_DOUBLE_EQ(a.x_p, sc.start.x);
    EXPECT_DOUBLE_EQ(b.x_p, sc.end.x);
    for (const TrajectoryPoint* p : {&a, &b}) {
      EXPECT_NEAR(p->dx_p, 0.0, 1e-12);
      EXPECT_NEAR(p->dy_p, 0.0, 1e-12);
      EXPECT_NEAR(p->dl, 0.0, 1e-12);
      EXPECT_NEAR(p->theta, 0.0, 1e-12);
      EXPECT_NEAR(p->dtheta, 0.0, 1e-12);
    }
    EXPECT_NEAR(a.y_p, sc.start.depth, 1e-12);
    EXPECT_NEAR(a.l, sc.start.depth, 1e-12);
    EXPECT_NEAR(b.y_p, sc.end.depth, 1e-12);
    EXPECT_NEAR(b.l, sc.end.depth, 1e-12);
    EXPECT_NEAR(a.t, 0.0, 1e-12);
    EXPECT_NEAR(b.t, solution.final_time, 1e-12);
    EXPECT_NEAR(b.E_T + b.E_H, solution.energy_total(), 1e-12);
  }
}

TEST_F(PaperSolve, SlowerAndCheaperAsAlphaFalls) {
  const Solution& fast = At(0.99);
  const Solution& middle = At(0.5);
  const Solution& cheap = At(0.01);
  EXPECT_LT(fast.final_time, middle.final_time);
  EXPECT_LT(middle.final_time, cheap.final_time);
  EXPECT_GT(fast.energy_total(), middle.energy_total());
  EXPECT_GT(middle.energy_total(), cheap.energy_total());
}

// Integral of max(P, gamma P) dt along the collocation polynomials with each interval's own
// inputs, by composite Simpson in the unit coordinate (dt/dtau is a polynomial, finite at rest).
double RecomputedEnergy(const Solution& solution) {
  const transcription::CollocationProblem problem(solution.scenario);
  const double* x = solution.iterate.x.data();
  const double gamma[2] = {solution.scenario.regeneration.trolley,
                           solution.scenario.regeneration.hoist};
  const int steps = 64;
  double energy = 0.0;
  for (int k = 0; k < problem.layout().intervals(); ++k) {
    const double h = problem.grid()[k + 1] - problem.grid()[k];
    auto integrand = [&](double tau) {
      double s[model::kNumSpatialStates], slope[model::kNumSpatialStates], u[2], power[2];
      problem.StateAt(x, k, tau, s);
      problem.StateSlopeAt(x, k, tau, slope);
      problem.InputsOf(x, k, u);
      model::SpatialPowers(s, u, power);
      const double dt_dtau = h * slope[model::kTime];
      return (model::SuppliedPower(power[0], gamma[0]) + model::SuppliedPower(power[1], gamma[1])) *
             dt_dtau;
    };
    for (int i = 0; i < steps; ++i) {
      const double a = static_cast<double>(i) / steps, b = static_cast<double>(i + 1) / steps;
      energy += (b - a) / 6.0 * (integrand(a) + 4.0 * integrand(0.5 * (a + b)) + integrand(b));
    }
  }
  return energy;
}

TEST_F(PaperSolve, EpigraphEnergyBoundsTheRecomputedEnergy) {
  for (const auto& [alpha, solution] : solutions_) {
    const double recomputed = RecomputedEnergy(solution);
    SCOPED_TRACE(::testing::Message() << "alpha " << alpha << " epigraph "
                                      << solution.energy_total() << " recomputed " << recomputed);
    EXPECT_GT(recomputed, 0.0);
    EXPECT_GE(solution.energy_total(), recomputed - 1e-4 * recomputed);
    // ... and it is a tight bound, not a loose one.
    // Measured overestimates: 0.036 % (alpha 0.01), 0.25 % (0.5), 0.59 % (0.99).
    EXPECT_LE(solution.energy_total(), 1.01 * recomputed);
  }
}

// ---------------------------------------------------------------------------------------------
// Graded grids and the stack margin, checked against the stacks' step profile as written in the
// scenario, not through the library's bounds.

// With d = 1 the depth is a straight line between consecutive grid points. For every stack and
// every interval it overlaps, the worst of h - height - y_p over the overlap is at one of its
// ends. Returns the smallest such clearance and where it is.
struct LineClearance {
  double value = 1e300, x = 0.0;
};

LineClearance ClearanceOfTheLinesOverStacks(const Solution& solution) {
  const Scenario& sc = solution.scenario;
  std::vector<const TrajectoryPoint*> ends;
  for (const TrajectoryPoint& p : solution.trajectory)
    if (p.is_interval_end) ends.push_back(&p);
  LineClearance worst;
  for (size_t i = 0; i + 1 < ends.size(); ++i) {
    const TrajectoryPoint& a = *ends[i];
    const TrajectoryPoint& b = *ends[i + 1];
    for (const Stack& stack : sc.stacks) {
      const double from = std::max(stack.from, a.x_p), to = std::min(stack.to, b.x_p);
      if (from > to) continue;  // the stack is not under this interval
      for (double x : {from, to}) {
        const double depth = a.y_p + (b.y_p - a.y_p) * (x - a.x_p) / (b.x_p - a.x_p);
        const double clearance = sc.rail_height - stack.height - depth;
        if (clearance < worst.value) worst = {clearance, x};
      }
    }
  }
  return worst;
}

Solution SolvePaper(const std::function<void(Scenario&)>& change) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  change(scenario);
  return Solve(scenario, SolveOptions{});
}

TEST(GradedPaperSolve, ConvergesAndTheLinesBetweenGridPointsClearEveryStack) {
  // The graded grid misses the stack edges 0.1 .. 0.9, so a bound at the grid points alone
  // could let the straight line between two of them cut a stack corner.
  const Solution solution = SolvePaper([](Scenario& s) {
    s.discretization.grid = kGradedGrid;
    s.discretization.grading = 0.5;
  });
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const transcription::CollocationProblem problem(solution.scenario);
  int edges_on_grid = 0;
  for (const Stack& stack : solution.scenario.stacks)
    for (double edge : {stack.from, stack.to})
      if (edge > 0.0 && edge < 1.0)
        edges_on_grid += std::count(problem.grid().begin(), problem.grid().end(), edge);
  EXPECT_EQ(edges_on_grid, 2);  // only the middle, 0.5: the end of one stack, start of the next
  // Close to the uniform grid's optimum (1.4739): a different discretization of the same problem.
  EXPECT_NEAR(solution.summary.objective, 1.474, 0.01);
  for (const TrajectoryPoint& p : solution.trajectory) {
    EXPECT_GE(p.clearance, -kBoundTolerance) << "x_p " << p.x_p;
    EXPECT_GE(p.y_p, solution.scenario.limits.min_depth - kBoundTolerance) << "x_p " << p.x_p;
  }
  const LineClearance lines = ClearanceOfTheLinesOverStacks(solution);
  EXPECT_GE(lines.value, -kBoundTolerance) << "at x_p " << lines.x;
}

TEST(ClearancePaperSolve, KeepsEveryPointTheMarginBelowTheStackTops) {
  constexpr double kMargin = 0.02;
  const Solution solution = SolvePaper([](Scenario& s) { s.limits.clearance = kMargin; });
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const LineClearance lines = ClearanceOfTheLinesOverStacks(solution);
  EXPECT_GE(lines.value, kMargin - kBoundTolerance) << "at x_p " << lines.x;
  // The margin is active somewhere (else this test would not test it), and it costs: the
  // paper's optimum without it is 1.4739.
  EXPECT_LT(lines.value, kMargin + 1e-4) << "at x_p " << lines.x;
  EXPECT_GT(solution.summary.objective, 1.4739);
}

TEST(Solve, InvalidScenarioIsReportedNotSolved) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.alpha = 0.0;
  const Solution solution = Solve(scenario, SolveOptions{});
  EXPECT_EQ(solution.summary.status, SolveStatus::kInvalidInput);
  EXPECT_NE(solution.summary.message.find("alpha"), std::string::npos);
  EXPECT_TRUE(solution.trajectory.empty());
}

TEST(Solve, IterationLimitIsReportedAsSuch) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 20;
  SolveOptions options;
  options.max_iterations = 3;
  const Solution solution = Solve(scenario, options);
  EXPECT_EQ(solution.summary.status, SolveStatus::kIterationLimit);
  EXPECT_EQ(solution.summary.solver_status, "Maximum_Iterations_Exceeded");
  EXPECT_FALSE(solution.summary.converged());
}

}  // namespace
}  // namespace stsopt
