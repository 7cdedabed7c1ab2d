// The paper scenario end to end: convergence, every bound at every point, the time/energy
// trade-off, and the epigraph energy against the energy recomputed from the powers.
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
      Scenario scenario = PaperScenario();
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

TEST_F(PaperSolve, MatchesTheReferenceObjectiveAtAlphaHalf) {
  // Issue 2: objective about 1.474, final time about 2.75 s, energy about 0.195 J.
  const Solution& s = At(0.5);
  EXPECT_NEAR(s.summary.objective, 1.474, 1e-3);
  EXPECT_NEAR(s.final_time, 2.75, 0.01);
  EXPECT_NEAR(s.energy_total(), 0.195, 0.002);
  EXPECT_NEAR(s.summary.objective, 0.5 * s.final_time + 0.5 * s.energy_total(), 1e-9);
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
    EXPECT_GE(solution.energy_total(), recomputed - 1e-3 * recomputed);
    // ... and it is a tight bound, not a loose one.
    EXPECT_LE(solution.energy_total(), 1.05 * recomputed);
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
  Scenario scenario = PaperScenario();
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
  Scenario scenario = PaperScenario();
  scenario.alpha = 0.0;
  const Solution solution = Solve(scenario, SolveOptions{});
  EXPECT_EQ(solution.summary.status, SolveStatus::kInvalidInput);
  EXPECT_NE(solution.summary.message.find("alpha"), std::string::npos);
  EXPECT_TRUE(solution.trajectory.empty());
}

TEST(Solve, IterationLimitIsReportedAsSuch) {
  Scenario scenario = PaperScenario();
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
