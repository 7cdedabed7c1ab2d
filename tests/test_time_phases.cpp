// The three-phase problem of issue 9 ("phases": "timed_ends"): time-domain phases at both ends
// of the paper's spatial phase. Checked against the time-domain replay of its own inputs (an
// independent integration of the model), against its windows and junction speed, and against
// the single-phase problem, which must stay what it was.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "model/crane_model.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"

namespace stsopt {
namespace {

using Problem = transcription::CollocationProblem;

// The paper's N 100, d 1 with timed ends of 12 time intervals (the setting these numbers were
// measured with; the default is N 30, d 2, 8: VerifyingPaper below).
Scenario TimedPaper(double alpha) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.phases = kTimedEndsPhases;
  scenario.discretization.time_intervals = 12;
  scenario.alpha = alpha;
  return scenario;
}

class TimedEndsSolve : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (double alpha : {0.99, 0.5, 0.01}) {
      solutions_[alpha] = Solve(TimedPaper(alpha), SolveOptions{});
      verifications_[alpha] = Verify(solutions_[alpha]);
    }
  }
  static std::map<double, Solution> solutions_;
  static std::map<double, Verification> verifications_;
};
std::map<double, Solution> TimedEndsSolve::solutions_;
std::map<double, Verification> TimedEndsSolve::verifications_;

TEST_F(TimedEndsSolve, ConvergesAtEveryAlphaAndAtAlphaHalfNearTheSinglePhaseOptimum) {
  for (const auto& [alpha, solution] : solutions_)
    EXPECT_TRUE(solution.summary.converged()) << alpha << ": " << solution.summary.FullReport();
  // The same move and model: only the discretization of the ends differs (1.4738862 with one
  // spatial phase; the spatial grid's end intervals cost it a little more).
  const Solution& half = solutions_.at(0.5);
  EXPECT_NEAR(half.summary.objective, 1.4738862, 0.01 * 1.4738862);
  EXPECT_NEAR(half.summary.objective, 0.5 * half.final_time + 0.5 * half.energy_total(), 1e-9);
}

TEST_F(TimedEndsSolve, TheOpenLoopReplayEndsWithinAFewMillimetresOfTheTarget) {
  // The paper's single phase ends 4.6 mm off, 25.7 mm deep and at 49.5 mm/s, 13.4 mm inside a
  // stack (README, Accuracy). Not yet the 1 mm and 1 mm/s: measured here up to 2.2 mm
  // off, 1.4 mm deep, 2.8 mm/s in depth rate (alpha 0.01 and 0.99); 4.5 mm/s and 23 mrad/s of
  // sway rate at alpha 0.5, which the spatial phase's d = 1 discretization leaves.
  for (const auto& [alpha, v] : verifications_) {
    ASSERT_TRUE(v.open_loop.replayed) << alpha << ": " << v.open_loop_failure;
    EXPECT_LT(std::fabs(v.open_loop.end_position_error), 3e-3) << alpha;
    EXPECT_LT(std::fabs(v.open_loop.end_depth_error), 3e-3) << alpha;
    EXPECT_LT(std::fabs(v.open_loop.end_rope_error), 3e-3) << alpha;
    EXPECT_LT(std::fabs(v.open_loop.end_depth_rate_error), 3e-3) << alpha;
    EXPECT_LT(std::fabs(v.open_loop.end_rope_rate_error), 3e-3) << alpha;
    EXPECT_LT(std::fabs(v.open_loop.end_speed_error), 10e-3) << alpha;
    EXPECT_LT(std::fabs(0.3 * v.open_loop.end_sway_rate_error), 20e-3)
        << alpha;  // l dtheta, l = 0.3 m
    EXPECT_GT(v.open_loop.clearance, -1e-3) << alpha;
  }
}

TEST_F(TimedEndsSolve, TheTrajectoryRunsThroughThePhasesInOrderOfTime) {
  const Solution& solution = solutions_.at(0.5);
  const transcription::CollocationProblem problem(solution.scenario);
  const double v_min = problem.min_junction_speed();
  EXPECT_GT(v_min, 0.0);
  const auto& points = solution.trajectory;
  ASSERT_FALSE(points.empty());
  EXPECT_EQ(points.front().phase, 0);
  EXPECT_EQ(points.back().phase, 2);
  int spatial_points = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    const TrajectoryPoint &a = points[i - 1], &b = points[i];
    EXPECT_GE(b.phase, a.phase) << i;
    EXPECT_GT(b.t, a.t) << i;
    EXPECT_GE(b.x_p, a.x_p - 1e-9) << i;
    EXPECT_GE(b.interval, a.interval) << i;
    if (b.phase == 1) ++spatial_points;
    // Every junction moves at v_min or faster.
    if (b.phase != a.phase) EXPECT_GE(b.dx_p, v_min * (1 - 1e-9)) << i;
  }
  EXPECT_GT(spatial_points, 100);
  // The time phases stay inside their windows and below their one depth bound.
  for (const TrajectoryPoint& p : points) {
    if (p.phase == 1) continue;
    const transcription::TimeWindow& w =
        p.phase == 0 ? problem.lift_off()->window() : problem.set_down()->window();
    EXPECT_GE(p.x_p, w.from - 1e-9);
    EXPECT_LE(p.x_p, w.to + 1e-9);
    EXPECT_LE(p.y_p, w.max_depth + 1e-7);
  }
  // Time and energy at the end are those of the last point, over all three phases.
  EXPECT_DOUBLE_EQ(solution.final_time, points.back().t);
  EXPECT_DOUBLE_EQ(solution.energy_trolley, points.back().E_T);
  EXPECT_DOUBLE_EQ(solution.energy_hoist, points.back().E_H);
  EXPECT_NEAR(points.back().x_p, 1.0, 1e-12);
  EXPECT_NEAR(points.back().dx_p, 0.0, 1e-12);
}

// The default discretization, the setting that meets issue 9's bound on paper (README, Timed
// ends): d = 2 on 30 spatial intervals, 8 time intervals per end phase. Before the time phases'
// x_p could leave their window by a hair and dx_p could dip below 0 it found a lift-first local
// optimum (1.560 at alpha 0.5).
Scenario VerifyingPaper(double alpha) {
  Scenario scenario = PaperScenario();
  scenario.alpha = alpha;
  return scenario;
}

TEST(DefaultDiscretization, IsTimedEndsOnThirtyIntervalsOfDegreeTwo) {
  const Discretization d = PaperScenario().discretization;
  EXPECT_EQ(d.phases, kTimedEndsPhases);
  EXPECT_EQ(d.intervals, 30);
  EXPECT_EQ(d.degree, 2);
  EXPECT_EQ(d.time_intervals, 8);
  EXPECT_EQ(d.grid, kUniformGrid);
  // The paper's own setting is one name away.
  const Discretization paper = PaperScenario(kSpatialPhases).discretization;
  EXPECT_EQ(paper.phases, kSpatialPhases);
  EXPECT_EQ(paper.intervals, 100);
  EXPECT_EQ(paper.degree, 1);
}

class VerifyingTimedEnds : public ::testing::TestWithParam<double> {};

// `stsopt solve paper` as it is: the replay bound of issue 9 at alpha 0.01, 0.5 and 0.99.
TEST_P(VerifyingTimedEnds, ReplaysWithinAMillimetreAndAMillimetrePerSecondClearOfEveryStack) {
  const double alpha = GetParam();
  const Solution solution = Solve(VerifyingPaper(alpha), SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  // The same optimum as the d = 1, N = 100 three-phase problem (0.1723372, 1.4706922,
  // 2.6812978), within the 1 mm plan margin's cost.
  const std::map<double, double> d1_objective = {{0.01, 0.1723372}, {0.5, 1.4706922},
                                                 {0.99, 2.6812978}};
  EXPECT_NEAR(solution.summary.objective, d1_objective.at(alpha), 0.02 * d1_objective.at(alpha));
  const Verification v = Verify(solution);
  ASSERT_TRUE(v.open_loop.replayed) << v.open_loop_failure;
  EXPECT_LT(std::fabs(v.open_loop.end_position_error), 1e-3);
  EXPECT_LT(std::fabs(v.open_loop.end_depth_error), 1e-3);
  EXPECT_LT(std::fabs(v.open_loop.end_speed_error), 1e-3);            // dx_p
  EXPECT_LT(std::fabs(v.open_loop.end_depth_rate_error), 1e-3);       // dy_p
  EXPECT_LT(std::fabs(v.open_loop.end_rope_rate_error), 1e-3);        // dl
  EXPECT_LT(std::fabs(0.3 * v.open_loop.end_sway_rate_error), 1e-3);  // l dtheta, l = 0.3 m at rest
  // The plan keeps 1 mm above the stacks; the replay keeps most of it (0.99 mm measured).
  EXPECT_GT(v.open_loop.clearance, 0.5e-3);
  EXPECT_TRUE(v.verified()) << v.reason;
}

INSTANTIATE_TEST_SUITE_P(PaperAlphas, VerifyingTimedEnds, ::testing::Values(0.01, 0.5, 0.99));

// The fastest moves ride limits.min_depth; a paper sweep's warm-started alpha 0.99 broke it by
// 0.5 mm in the drive replay. With timed ends every moving node keeps the plan margin from it
// (1e-3 of max(travel 1 m, rail 0.75 m): 1 mm) in every phase; the single phase keeps the bound.
TEST(TimedEnds, ThePlanKeepsItsMarginFromTheMinimumDepth) {
  const double min_depth = PaperScenario(kSpatialPhases).limits.min_depth;
  for (const bool timed : {true, false}) {
    Scenario scenario = VerifyingPaper(0.99);
    if (!timed) scenario.discretization.phases = kSpatialPhases;
    const transcription::CollocationProblem problem(scenario);
    std::vector<double> lower(problem.num_variables()), upper(problem.num_variables());
    problem.VariableBounds(lower.data(), upper.data());
    const double expected = min_depth + (timed ? 1e-3 : 0.0);
    std::vector<const transcription::VariableLayout*> layouts = {&problem.layout()};
    for (auto phase : {Problem::kLiftOff, Problem::kSetDown})
      if (problem.TimePhase(phase) != nullptr)
        layouts.push_back(&problem.TimePhase(phase)->layout());
    ASSERT_EQ(layouts.size(), timed ? 3u : 1u);
    for (const transcription::VariableLayout* layout : layouts) {
      for (int node = 1; node + 1 < layout->num_nodes(); ++node)
        EXPECT_NEAR(lower[layout->state(node, model::kSpatialDepth)], expected, 1e-12)
            << "timed " << timed << ", node " << node;
    }
  }
}

TEST(TimedEnds, TheSinglePhaseOptionStillGivesThePapersOptimum) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.phases = kSpatialPhases;
  const Solution solution = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(solution.summary.converged());
  EXPECT_NEAR(solution.summary.objective, 1.4738862, 1e-6);
  for (const TrajectoryPoint& p : solution.trajectory) EXPECT_EQ(p.phase, 1);
}

TEST(TimedEnds, AWindowThatWouldCutAHigherStackIsRefused) {
  // A 0.5 m stack from x = 0.03 m: the start, 0.3 m deep, is below its top (0.25 m deep), and
  // the lift-off window (the first 5 % of the travel) reaches over it.
  Scenario scenario = TimedPaper(0.5);
  scenario.stacks.front().to = 0.03;
  scenario.stacks.insert(scenario.stacks.begin() + 1, Stack{0.03, 0.1, 0.5});
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const transcription::CollocationProblem problem(scenario);
  EXPECT_NE(problem.grid_conflict().find("discretization: the start depth"), std::string::npos)
      << problem.grid_conflict();
  const Solution solution = Solve(scenario, SolveOptions{});
  EXPECT_EQ(solution.summary.status, SolveStatus::kInvalidInput);
  // The single phase can hold it: its first interval does not reach the higher stack.
  scenario.discretization.phases = kSpatialPhases;
  EXPECT_EQ(transcription::CollocationProblem(scenario).grid_conflict(), "");
}

// The box stands on its stack (the start 0.45 m deep on the 0.30 m stack, level with its top)
// with a 10 mm clearance: the lift-off phase holds it 10 mm above that stack, so it cannot move
// off without rising first. Before, only the bare top was compared, and IPOPT toiled for hundreds
// of iterations to call such a move infeasible; now it is exit 2 asking for the lift, and the
// lift it asks for is enough.
TEST(TimedEnds, ARestPointLevelWithItsStackTopNeedsALiftOfTheClearance) {
  Scenario scenario = TimedPaper(0.5);
  scenario.limits.clearance = 0.01;
  scenario.start.depth = scenario.rail_height - scenario.stacks.front().height;
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const std::string conflict = transcription::CollocationProblem(scenario).grid_conflict();
  EXPECT_EQ(conflict.rfind("discretization: the start depth 0.45 is below the top of a stack "
                           "(height 0.3) less limits.clearance 0.01 (depth 0.44)", 0),
            0u)
      << conflict;
  EXPECT_NE(conflict.find("a start.lift of 0.01 m or more"), std::string::npos) << conflict;
  EXPECT_EQ(Solve(scenario, SolveOptions{}).summary.status, SolveStatus::kInvalidInput);
  scenario.start.vertical_travel = 0.01;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  EXPECT_EQ(transcription::CollocationProblem(scenario).grid_conflict(), "");
}

TEST(TimedEnds, BadPhaseSettingsNameTheirField) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  std::string error;
  scenario.discretization.phases = "three";
  EXPECT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind("discretization.phases:", 0), 0u) << error;
  scenario.discretization.phases = kTimedEndsPhases;
  scenario.discretization.time_intervals = 0;
  EXPECT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind("discretization.time_intervals:", 0), 0u) << error;
}

}  // namespace
}  // namespace stsopt
