// The spatial grid: uniform and graded points, the stacks each point has to clear on a grid that
// misses the stack edges, and the depth bounds the collocation problem puts on its nodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/crane_model.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"
#include "transcription/grid.h"
#include "transcription/grid_obstacles.h"

namespace stsopt::transcription {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(UniformGrid, IsEquallySpacedAndLandsOnTheStackEdges) {
  const std::vector<double> x = UniformGrid(0.0, 1.0, 100);
  ASSERT_EQ(x.size(), 101u);
  EXPECT_EQ(x.front(), 0.0);
  EXPECT_EQ(x.back(), 1.0);
  for (int k = 1; k <= 100; ++k) EXPECT_NEAR(x[k] - x[k - 1], 0.01, 1e-15);
  for (int k : {10, 30, 50, 70, 90}) EXPECT_EQ(x[k], k / 100.0);  // the paper's stack edges
}

TEST(GradedGrid, IsIncreasingExactAtBothEndsAndSymmetric) {
  for (int intervals : {2, 7, 100, 101}) {
    for (double grading : {0.25, 0.5, 1.0}) {
      SCOPED_TRACE(testing::Message() << "N " << intervals << " grading " << grading);
      const double x_start = -0.25, x_end = 1.5, length = x_end - x_start;
      const std::vector<double> x = GradedGrid(x_start, x_end, intervals, grading);
      ASSERT_EQ(x.size(), static_cast<size_t>(intervals + 1));
      EXPECT_EQ(x.front(), x_start);
      EXPECT_EQ(x.back(), x_end);
      for (int k = 1; k <= intervals; ++k) EXPECT_GT(x[k], x[k - 1]) << "k " << k;
      for (int k = 0; k <= intervals; ++k)
        EXPECT_NEAR(x[k] - x_start, x_end - x[intervals - k], 1e-15 * length) << "k " << k;
      // The formula itself, at a point of the first half.
      const int k = intervals / 3;
      const double u = static_cast<double>(k) / intervals;
      EXPECT_NEAR(x[k], x_start + length * ((1 - grading) * u +
                                            grading * 0.5 * (1 - std::cos(M_PI * u))),
                  1e-15 * length);
    }
  }
}

TEST(GradedGrid, EndIntervalsShrinkAsTheGradingGrows) {
  const int intervals = 100;
  double previous_first = kInf;
  for (double grading : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const std::vector<double> x = GradedGrid(0.0, 1.0, intervals, grading);
    const double first = x[1] - x[0], last = x[intervals] - x[intervals - 1];
    EXPECT_LT(first, previous_first) << "grading " << grading;
    EXPECT_NEAR(last, first, 1e-15);
    // ... and the middle ones grow to make up for it.
    EXPECT_GE(x[intervals / 2 + 1] - x[intervals / 2], 0.01 - 1e-15) << "grading " << grading;
    previous_first = first;
  }
  // The full cosine: the end interval is (1 - cos(pi / N)) / 2 ~ pi^2 / (4 N^2) long.
  const std::vector<double> cosine = GradedGrid(0.0, 1.0, intervals, 1.0);
  EXPECT_NEAR(cosine[1], 0.5 * (1 - std::cos(M_PI / intervals)), 1e-17);
}

TEST(GradedGrid, GradingZeroIsTheUniformGrid) {
  for (int intervals : {3, 100}) {
    const std::vector<double> graded = GradedGrid(0.0, 1.0, intervals, 0.0);
    const std::vector<double> uniform = UniformGrid(0.0, 1.0, intervals);
    EXPECT_EQ(graded, uniform);
  }
}

TEST(GridOf, FollowsTheScenarioDiscretization) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 40;
  EXPECT_EQ(GridOf(scenario), UniformGrid(0.0, 1.0, 40));
  scenario.discretization.grid = kGradedGrid;
  scenario.discretization.grading = 0.7;
  EXPECT_EQ(GridOf(scenario), GradedGrid(0.0, 1.0, 40, 0.7));
  // The collocation problem and so the trajectory use it.
  const CollocationProblem problem(scenario);
  EXPECT_EQ(problem.grid(), GradedGrid(0.0, 1.0, 40, 0.7));
}

// ---------------------------------------------------------------------------------------------
TEST(HighestStackWithin, CountsStacksReachingIntoTheOpenInterval) {
  const Scenario paper = PaperScenario(kSpatialPhases);  // 0.30 | 0.35 | 0.40 | 0.50 | 0.55 | 0.30, edges 0.1 ..
  EXPECT_EQ(HighestStackWithin(paper, 0.0, 0.1), 0.30);     // touches 0.35 at 0.1 only
  EXPECT_EQ(HighestStackWithin(paper, 0.05, 0.15), 0.35);
  EXPECT_EQ(HighestStackWithin(paper, 0.85, 0.95), 0.55);
  EXPECT_EQ(HighestStackWithin(paper, 0.25, 0.65), 0.50);   // reaches into three stacks
  Scenario gap = PaperScenario(kSpatialPhases);
  gap.stacks = {{0.0, 0.4, 0.3}, {0.6, 1.0, 0.2}};
  EXPECT_EQ(HighestStackWithin(gap, 0.45, 0.55), 0.0);      // bare ground
  EXPECT_EQ(HighestStackWithin(gap, 0.45, 0.65), 0.2);
}

TEST(ObstaclesOn, AreTheStepProfileWhereEveryEdgeIsAGridPoint) {
  const Scenario paper = PaperScenario(kSpatialPhases);
  const std::vector<double> grid = UniformGrid(0.0, 1.0, 100);
  const GridObstacles obstacles = ObstaclesOn(paper, grid);
  for (int k = 0; k <= 100; ++k)
    EXPECT_EQ(obstacles.around_point[k], paper.StackHeightAt(grid[k])) << "x " << grid[k];
  for (int k = 0; k < 100; ++k)
    EXPECT_EQ(obstacles.within_interval[k], paper.StackHeightAt(0.5 * (grid[k] + grid[k + 1])));
}

TEST(ObstaclesOn, GridPointsBesideAnEdgeClearTheHigherStack) {
  const Scenario paper = PaperScenario(kSpatialPhases);
  const std::vector<double> grid = GradedGrid(0.0, 1.0, 100, 0.5);
  const GridObstacles obstacles = ObstaclesOn(paper, grid);
  // The interval holding the edge at 0.9 (0.55 before, 0.30 after): both of its ends and the
  // points inside it must clear 0.55, though the right end lies over the 0.30 stack.
  const int k =
      static_cast<int>(std::upper_bound(grid.begin(), grid.end(), 0.9) - grid.begin()) - 1;
  ASSERT_LT(grid[k], 0.9);
  ASSERT_GT(grid[k + 1], 0.9);
  EXPECT_EQ(paper.StackHeightAt(grid[k + 1]), 0.30);
  EXPECT_EQ(obstacles.around_point[k + 1], 0.55);
  EXPECT_EQ(obstacles.around_point[k], 0.55);
  EXPECT_EQ(obstacles.within_interval[k], 0.55);
  EXPECT_EQ(obstacles.around_point[k + 2], 0.30);  // one point further only the low stack
}

// ---------------------------------------------------------------------------------------------
// Upper depth bound of every node, in order of position, as the NLP gets them.
struct NodeBound {
  double x_p, max_depth;
};

std::vector<NodeBound> DepthBoundsOf(const Scenario& scenario) {
  const CollocationProblem problem(scenario);
  const VariableLayout& layout = problem.layout();
  std::vector<double> lower(problem.num_variables()), upper(problem.num_variables());
  problem.VariableBounds(lower.data(), upper.data());
  const std::vector<double>& grid = problem.grid();
  std::vector<NodeBound> bounds;
  for (int node = 0; node < layout.num_nodes(); ++node) {
    const int k = std::min(node / layout.degree(), layout.intervals() - 1);
    const int r = node - k * layout.degree();
    // Node positions: the state nodes {0, Gauss points but the last, 1} of the interval.
    double tau = r == layout.degree() ? 1.0 : 0.0;
    if (r > 0 && r < layout.degree()) tau = problem.collocation_points()[r - 1];
    bounds.push_back({grid[k] + (grid[k + 1] - grid[k]) * tau,
                      upper[layout.state(node, model::kSpatialDepth)]});
  }
  return bounds;
}

TEST(NodeDepthBounds, KeepTheClearanceOverStacksButNotOverBareGround) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.stacks = {{0.0, 0.4, 0.3}, {0.6, 1.0, 0.2}};  // bare ground on (0.4, 0.6)
  scenario.limits.clearance = 0.05;
  scenario.discretization.intervals = 20;
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const std::vector<NodeBound> bounds = DepthBoundsOf(scenario);
  int over_ground = 0;
  for (size_t i = 1; i + 1 < bounds.size(); ++i) {  // the rest points are fixed
    const NodeBound& b = bounds[i];
    SCOPED_TRACE(testing::Message() << "x_p " << b.x_p);
    if (b.x_p <= 0.4 + 1e-12) {
      EXPECT_NEAR(b.max_depth, 0.75 - 0.3 - 0.05, 1e-15);
    } else if (b.x_p >= 0.6 - 1e-12) {
      EXPECT_NEAR(b.max_depth, 0.75 - 0.2 - 0.05, 1e-15);
    } else {
      EXPECT_EQ(b.max_depth, 0.75);  // the ground: no margin
      ++over_ground;
    }
  }
  EXPECT_EQ(over_ground, 3);  // 0.45, 0.5, 0.55
}

TEST(NodeDepthBounds, OnAGradedGridEveryNodeClearsTheStacksAroundIt) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization = {30, 2, 1, kGradedGrid, 0.6, kSpatialPhases};
  const std::vector<NodeBound> bounds = DepthBoundsOf(scenario);
  // Independently of GridObstacles: a node may hang no deeper than the top of any stack that
  // reaches into the span between its neighbouring nodes.
  for (size_t i = 1; i + 1 < bounds.size(); ++i) {
    double highest = 0.0;
    for (const Stack& stack : scenario.stacks)
      if (stack.from < bounds[i + 1].x_p && stack.to > bounds[i - 1].x_p)
        highest = std::max(highest, stack.height);
    EXPECT_LE(bounds[i].max_depth, scenario.rail_height - highest + 1e-15)
        << "x_p " << bounds[i].x_p;
  }
}

TEST(GradedSolve, TheLinesBetweenGridPointsClearTheCornersOfAStackBetweenThem) {
  // Deep at both ends over bare ground, one tall stack in the middle whose edges 0.4 and 0.6 no
  // grid point hits: the optimum hugs both corners, and with d = 1 the depth is a straight line
  // between grid points, which must not pass through them. Checked at the corners themselves,
  // from the step profile written here, not through the library's bounds.
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.start.depth = scenario.end.depth = 0.5;
  scenario.stacks = {{0.4, 0.6, 0.45}};
  scenario.discretization = {30, 1, 1, kGradedGrid, 0.5, kSpatialPhases};
  const Solution solution = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const std::vector<double> grid = CollocationProblem(scenario).grid();
  for (double corner : {0.4, 0.6})
    ASSERT_EQ(std::count(grid.begin(), grid.end(), corner), 0) << corner << " is a grid point";

  double worst = kInf;
  const TrajectoryPoint* previous = nullptr;
  for (const TrajectoryPoint& p : solution.trajectory) {
    if (!p.is_interval_end) continue;
    if (previous != nullptr) {
      for (double corner : {0.4, 0.6}) {
        if (corner < previous->x_p || corner > p.x_p) continue;
        const double depth = previous->y_p + (p.y_p - previous->y_p) *
                                                 (corner - previous->x_p) /
                                                 (p.x_p - previous->x_p);
        worst = std::min(worst, scenario.rail_height - 0.45 - depth);
      }
    }
    previous = &p;
  }
  EXPECT_GE(worst, -1e-6);
  EXPECT_LT(worst, 0.02);  // the payload does pass close to a corner
}

TEST(RestPoints, DeeperThanAStackInTheirFirstIntervalAreRefused) {
  // Start at depth 0.42 on the 0.30 stack at x = 0; the 0.35 stack from 0.1 leaves only 0.40.
  // With 4 intervals the first one, [0, 0.25], reaches over it: the straight line from the start
  // to the next grid point would cut through it.
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.start.depth = 0.42;
  scenario.discretization.intervals = 4;
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  EXPECT_NE(CollocationProblem(scenario).grid_conflict().find("start depth"), std::string::npos);
  const Solution solution = Solve(scenario, SolveOptions{});
  EXPECT_EQ(solution.summary.status, SolveStatus::kInvalidInput);
  EXPECT_EQ(solution.summary.message.rfind("discretization:", 0), 0u) << solution.summary.message;

  scenario.discretization.intervals = 100;  // the first interval [0, 0.01] stays on the 0.30
  EXPECT_EQ(CollocationProblem(scenario).grid_conflict(), "");
}

// ---------------------------------------------------------------------------------------------
// The margin next to a rest point (issue 15, item 1). The rest points need only be on the stack
// top; the moving payload keeps limits.clearance. With d = 1 the interpolated midpoint of the
// first interval leans half on the fixed start node, so a full margin there would force node 1
// down to h - s - 2 clearance.

// Start on top of a 0.5 stack over [0, 0.5] (h - s = 0.25), end on top of a 0.45 one.
Scenario StartOnTheStackTop(double clearance, int degree) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.stacks = {{0.0, 0.5, 0.5}, {0.5, 1.0, 0.45}};
  scenario.start.depth = 0.25;
  scenario.end.depth = 0.30;
  scenario.limits.clearance = clearance;
  scenario.discretization.intervals = 20;
  scenario.discretization.degree = degree;
  return scenario;
}

TEST(RestIntervalMargin, TheNodeNextToTheRestPointNeedsTheMarginOnce) {
  // The reproduction: at clearance 0.06, h - s - 2 clearance = 0.13 is below min_depth,
  // and the solve was Infeasible_Problem_Detected.
  const Solution infeasible_before = Solve(StartOnTheStackTop(0.06, 1), SolveOptions{});
  EXPECT_TRUE(infeasible_before.summary.converged()) << infeasible_before.summary.FullReport();

  // At 0.04 the old rows held node 1 (x_p = 0.05) at h - s - 2 clearance = 0.17 exactly.
  const Solution solution = Solve(StartOnTheStackTop(0.04, 1), SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const TrajectoryPoint* node1 = nullptr;
  for (const TrajectoryPoint& p : solution.trajectory)
    if (p.is_interval_end && p.interval == 1) node1 = &p;
  ASSERT_NE(node1, nullptr);
  ASSERT_DOUBLE_EQ(node1->x_p, 0.05);
  const double top = 0.75 - 0.5;
  EXPECT_LE(node1->y_p, top - 0.04 + 1e-7);  // the moving node keeps the margin ...
  EXPECT_GT(node1->y_p, top - 2 * 0.04 + 0.01);  // ... once
}

TEST(RestIntervalMargin, WhatTheValidationAcceptsIsFeasible) {
  // With d = 1 the node bounds are all the depth rows ask for, and Scenario::IsValid checks
  // them: h - s - clearance >= min_depth. Up to clearance 0.1, where that is min_depth exactly:
  // every node over the first stack then hangs at min_depth, the start 0.1 deeper.
  for (double clearance : {0.04, 0.08, 0.1}) {
    SCOPED_TRACE(testing::Message() << "clearance " << clearance);
    const Scenario scenario = StartOnTheStackTop(clearance, 1);
    std::string error;
    ASSERT_TRUE(scenario.IsValid(&error)) << error;
    EXPECT_EQ(CollocationProblem(scenario).grid_conflict(), "");
    const Solution solution = Solve(scenario, SolveOptions{});
    EXPECT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  }
  Scenario too_much = StartOnTheStackTop(0.1 + 1e-9, 1);
  std::string error;
  EXPECT_FALSE(too_much.IsValid(&error));
  EXPECT_EQ(error.rfind("limits.clearance:", 0), 0u) << error;
}

TEST(RestIntervalMargin, ARowNoNodeValuesCanMeetIsRefusedBeforeSolving) {
  // d = 2, same boundary case: the quadratic from the start at 0.25 through nodes held at 0.15
  // (tau = 0.21 and 1) is at 0.15 - 0.577 * 0.1 at the last Gauss point (tau = 0.79), below
  // min_depth. No solver can meet that, so the grid check says so instead of IPOPT
  // reporting an infeasible problem.
  const Scenario scenario = StartOnTheStackTop(0.1, 2);
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const std::string conflict = CollocationProblem(scenario).grid_conflict();
  EXPECT_EQ(conflict.rfind("discretization: in the grid interval [0, 0.05] y_p", 0), 0u)
      << conflict;
  const Solution solution = Solve(scenario, SolveOptions{});
  EXPECT_EQ(solution.summary.status, SolveStatus::kInvalidInput);
  // With room left the same degree passes the check.
  EXPECT_EQ(CollocationProblem(StartOnTheStackTop(0.04, 2)).grid_conflict(), "");
}

}  // namespace
}  // namespace stsopt::transcription
