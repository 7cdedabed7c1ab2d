// Vertical lifts (issue 9 item 2): start.lift and end.lower are time phases with the trolley
// held still. Checked against the drive-level replay (an independent integration of the model
// with the drives' speed loops), against the lift height itself, and against the hoist limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"

namespace stsopt {
namespace {

using Problem = transcription::CollocationProblem;

constexpr double kTier = 2.591;  // one ISO box high [m]

// As built in: timed ends, N 30, d 2, 8 time intervals, a 0.6 m lift off the deck stack and a
// 3.2 m lowering onto the chassis beside the loaded lane.
Scenario Preset() {
  Scenario scenario;
  std::string error;
  EXPECT_TRUE(LoadScenario("post-panamax-discharge", &scenario, &error)) << error;
  return scenario;
}

// The preset's discharge, but the box starts 10 m down in the hold, in the cell beside the
// deck stack it used to stand on (rows 24.281..26.719 stay 32.137 m high): it rises 10 m
// through the cell guides to the neighbour's top plus the 0.5 m clearance before it moves.
Scenario HoldLift() {
  Scenario scenario = Preset();
  Stack& cell = scenario.stacks.back();  // [26.781, 28], under the start
  EXPECT_EQ(cell.height, 32.137);
  cell.height = 32.137 + scenario.limits.clearance - 10.0;
  scenario.start.depth = scenario.rail_height - cell.height;
  scenario.start.vertical_travel = 10.0;
  return scenario;
}

// The reverse move, truck to deck, onto the deck stack at x = 28 whose neighbour (rows
// 24.281..26.719) is one tier higher: the box comes down the last tier and the clearance
// straight. It leaves the chassis with the preset's 3.2 m lowering as its lift.
Scenario DeckSetDown(double lower) {
  Scenario scenario = Preset();
  std::swap(scenario.start, scenario.end);
  for (Stack& stack : scenario.stacks)
    if (stack.from == 24.281) stack.height += kTier;
  scenario.end.vertical_travel = lower;
  return scenario;
}

// The trajectory rows of one phase and the node where it ends (the next phase's first row, or
// the move's last).
std::vector<TrajectoryPoint> RowsOf(const Solution& solution, Problem::Phase phase) {
  std::vector<TrajectoryPoint> rows;
  const std::vector<TrajectoryPoint>& all = solution.trajectory;
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].phase != phase) continue;
    rows.push_back(all[i]);
    if (i + 1 < all.size() && all[i + 1].phase != phase) rows.push_back(all[i + 1]);
  }
  return rows;
}

// IPOPT relaxes bounds by 1e-8 of their size (bound_relax_factor) and meets rows to its tol.
bool AtMost(double value, double limit) { return value <= limit * (1 + 1e-7); }

// Issue 9's bar on a real crane: verified, and the drive replay ends within 1 cm of the target
// and 1 cm/s of rest in every speed (dx_p, dy_p, dl, l dtheta).
void ExpectVerifiedToACentimetre(const Solution& solution, const Scenario& scenario) {
  const Verification v = Verify(solution);
  EXPECT_TRUE(v.verified()) << VerificationReport(v);
  const ReplayMeasures& drive = v.drive.measures;
  ASSERT_TRUE(drive.replayed) << VerificationReport(v);
  EXPECT_FALSE(drive.hits_stack) << VerificationReport(v);
  EXPECT_LT(std::fabs(drive.end_position_error), 0.01);
  EXPECT_LT(std::fabs(drive.end_depth_error), 0.01);
  EXPECT_LT(std::fabs(drive.end_speed_error), 0.01);
  EXPECT_LT(std::fabs(drive.end_depth_rate_error), 0.01);
  EXPECT_LT(std::fabs(drive.end_rope_rate_error), 0.01);
  EXPECT_LT(std::fabs(scenario.end.depth * drive.end_sway_rate_error), 0.01);
}

class VerticalLiftSolve : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    hold_ = new Solution(Solve(HoldLift(), SolveOptions{}));
    deck_ = new Solution(Solve(DeckSetDown(kTier + 0.5), SolveOptions{}));
  }
  static void TearDownTestSuite() { delete hold_, delete deck_; }
  static Solution* hold_;
  static Solution* deck_;
};
Solution* VerticalLiftSolve::hold_ = nullptr;
Solution* VerticalLiftSolve::deck_ = nullptr;

TEST_F(VerticalLiftSolve, HoldLiftRisesTenMetresWithTheTrolleyStillThenMoves) {
  const Solution& solution = *hold_;
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const Scenario scenario = HoldLift();
  const std::vector<TrajectoryPoint> lift = RowsOf(solution, Problem::kHoistLift);
  ASSERT_GT(lift.size(), 2u);
  // The move's first rows are the lift's, from rest at the start.
  EXPECT_EQ(solution.trajectory.front().phase, Problem::kHoistLift);
  EXPECT_EQ(lift.front().t, 0.0);
  for (const TrajectoryPoint& p : lift) {
    EXPECT_NEAR(p.x_p, scenario.start.x, 1e-6) << "t " << p.t;
    EXPECT_NEAR(p.x_p - p.l * std::sin(p.theta), scenario.start.x, 1e-6) << "trolley, t " << p.t;
    EXPECT_TRUE(AtMost(std::fabs(p.dl), *scenario.limits.hoist_speed)) << p.dl << ", t " << p.t;
    EXPECT_TRUE(AtMost(p.F_H, scenario.limits.hoist_force.max)) << p.F_H << ", t " << p.t;
    if (p.phase == Problem::kHoistLift) EXPECT_EQ(p.F_T, 0.0);
  }
  EXPECT_EQ(lift.back().phase, Problem::kLiftOff);  // the node where the lift ends and A begins
  EXPECT_NEAR(lift.front().y_p - lift.back().y_p, 10.0, 1e-9);
  EXPECT_NEAR(lift.back().y_p, scenario.start.depth - 10.0, 1e-9);
  // Only after the lift does x move; the whole move keeps the hoist's limits.
  for (const TrajectoryPoint& p : solution.trajectory)
    EXPECT_TRUE(AtMost(std::fabs(p.dl), *scenario.limits.hoist_speed)) << "t " << p.t;
  const double lift_end = lift.back().t;
  EXPECT_GT(lift_end, 10.0 / *scenario.limits.hoist_speed - 1e-6);  // 10 m at most 1.5 m/s

  // The drive-level replay holds the trolley just as still over the lift's time.
  Replay driven;
  Verify(solution, {}, &driven);
  ASSERT_TRUE(driven.completed) << driven.failure;
  int lift_samples = 0;
  for (const ReplaySample& sample : driven.samples) {
    if (sample.t > lift_end) break;
    ++lift_samples;
    const double x_p = sample.state[model::kPosition];
    const double trolley = x_p - sample.state[model::kRope] * std::sin(sample.state[model::kSway]);
    EXPECT_NEAR(trolley, scenario.start.x, 1e-6) << "t " << sample.t;
    EXPECT_NEAR(x_p, scenario.start.x, 1e-6) << "t " << sample.t;
  }
  EXPECT_GT(lift_samples, 10);
  // Set down on the chassis with the preset's 3.2 m lowering beside the loaded lane (measured
  // before, without the lowering and without that lane: 10.4 mm into the chassis).
  ExpectVerifiedToACentimetre(solution, scenario);
}

TEST_F(VerticalLiftSolve, DeckBoxIsLoweredTheLastTierBesideItsHigherNeighbour) {
  const Solution& solution = *deck_;
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const Scenario scenario = DeckSetDown(kTier + 0.5);
  const std::vector<TrajectoryPoint> lower = RowsOf(solution, Problem::kHoistLower);
  ASSERT_GT(lower.size(), 2u);
  EXPECT_EQ(solution.trajectory.back().phase, Problem::kHoistLower);
  for (const TrajectoryPoint& p : lower) EXPECT_NEAR(p.x_p, scenario.end.x, 1e-6) << p.t;
  EXPECT_NEAR(lower.back().y_p - lower.front().y_p, kTier + 0.5, 1e-9);
  EXPECT_EQ(lower.back().t, solution.final_time);  // the move's last node
  // t_f and the energies span the lowering: its hoist regenerates while it lowers.
  EXPECT_GT(lower.back().t, lower.front().t);
  EXPECT_NEAR(solution.energy_hoist, solution.trajectory.back().E_H, 1e-9);
  ExpectVerifiedToACentimetre(solution, scenario);
}

// Bad input names the field; a lowering too short to clear the higher neighbour in the
// set-down phase's window is refused before any solve.
TEST(VerticalLiftInput, LoweringThatStartsBelowTheNeighbourIsRefused) {
  const Scenario scenario = DeckSetDown(1.0);
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const Solution solution = Solve(scenario, SolveOptions{});
  EXPECT_EQ(solution.summary.status, SolveStatus::kInvalidInput);
  EXPECT_NE(solution.summary.message.find("end.lower:"), std::string::npos)
      << solution.summary.message;
  // The neighbour's tier, 2.591 m, plus limits.clearance, 0.5 m: the set-down phase holds the box
  // that far above it.
  EXPECT_NE(solution.summary.message.find("at least 3.091"), std::string::npos)
      << solution.summary.message;
  // A lowering of the tier alone reaches the neighbour's top, not its clearance: refused too
  // (before, only the bare top counted, and IPOPT was left to find it infeasible).
  EXPECT_EQ(Solve(DeckSetDown(2.6), SolveOptions{}).summary.status, SolveStatus::kInvalidInput);
}

TEST(VerticalLiftInput, LiftAboveTheRopeOrDepthLimitsIsRefused) {
  Scenario scenario = HoldLift();
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  scenario.start.vertical_travel = scenario.start.depth - scenario.limits.min_depth + 0.01;
  EXPECT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind("start.lift:", 0), 0u) << error;
  EXPECT_NE(error.find("limits.min_depth"), std::string::npos) << error;

  scenario = HoldLift();
  scenario.limits.min_depth = 0.5;
  scenario.container.reset();
  scenario.start.vertical_travel = scenario.start.depth - 0.9;  // rope 0.9 < 1.0
  EXPECT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind("start.lift:", 0), 0u) << error;
  EXPECT_NE(error.find("limits.rope_length[0]"), std::string::npos) << error;

  scenario = DeckSetDown(-0.1);
  EXPECT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind("end.lower: must be >= 0", 0), 0u) << error;
}

TEST(VerticalLiftInput, NeedsTimedEnds) {
  Scenario scenario = HoldLift();
  scenario.discretization.phases = kSpatialPhases;
  std::string error;
  EXPECT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind("start.lift:", 0), 0u) << error;
  EXPECT_NE(error.find("timed_ends"), std::string::npos) << error;
}

TEST(VerticalLiftInput, ScenarioFilesReadAndWriteLiftAndLowerStrictly) {
  Scenario scenario = DeckSetDown(3.0);
  scenario.start.vertical_travel = 0.25;
  Scenario read;
  std::string error;
  ASSERT_TRUE(ParseScenario(ScenarioToJson(scenario), &read, &error)) << error;
  EXPECT_EQ(read.start.vertical_travel, 0.25);
  EXPECT_EQ(read.end.vertical_travel, 3.0);
  // Each end has its own word: a lift at the end is not a lowering.
  std::string text = ScenarioToJson(scenario);
  const size_t lower = text.find("\"lower\"");
  ASSERT_NE(lower, std::string::npos);
  text.replace(lower, 7, "\"lift\"");
  EXPECT_FALSE(ParseScenario(text, &read, &error));
  EXPECT_NE(error.find("end"), std::string::npos) << error;
  EXPECT_NE(error.find("lift"), std::string::npos) << error;
  // Without them the file has neither key, as before.
  EXPECT_EQ(ScenarioToJson(PaperScenario(kSpatialPhases)).find("\"lift\""), std::string::npos);
}

}  // namespace
}  // namespace stsopt
