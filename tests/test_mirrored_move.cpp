// Both directions: a loading move (end.x < start.x) is solved as its mirror image and reported in
// its own coordinates. The paper reflected about x = 0.5 must give the paper's numbers with
// x_p -> 1 - x_p and every signed horizontal quantity negated, and replay the same way.
#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "transcription/solver_frame.h"

namespace stsopt {
namespace {

// x -> 1 - x: from the ship side at 1 to the quay at 0, over the same stacks.
Scenario PaperLoading() {
  Scenario s = PaperScenario(kSpatialPhases);
  s.name = "paper_loading";
  s.start.x = 1.0;
  s.end.x = 0.0;
  s.stacks.clear();
  const std::vector<Stack> paper = PaperScenario(kSpatialPhases).stacks;
  for (auto stack = paper.rbegin(); stack != paper.rend(); ++stack)
    s.stacks.push_back({1.0 - stack->to, 1.0 - stack->from, stack->height});
  return s;
}

struct Pair {
  Solution unloading, loading;
};

const Pair& Solved() {
  static const Pair pair{Solve(PaperScenario(kSpatialPhases), SolveOptions{}),
                         Solve(PaperLoading(), SolveOptions{})};
  return pair;
}

TEST(MirroredMove, MirroringTwiceGivesTheScenarioBack) {
  Scenario s = PaperLoading();
  s.limits.trolley_force = {-0.5, 2.0};
  const Scenario mirror = transcription::Mirrored(s);
  EXPECT_EQ(mirror.start.x, -1.0);
  EXPECT_EQ(mirror.end.x, 0.0);
  EXPECT_EQ(mirror.limits.trolley_force.min, -2.0);
  EXPECT_EQ(mirror.limits.trolley_force.max, 0.5);
  ASSERT_EQ(mirror.stacks.size(), s.stacks.size());
  EXPECT_EQ(mirror.stacks.front().from, -1.0);  // the stack at the start comes first
  EXPECT_EQ(mirror.stacks.front().height, s.stacks.back().height);
  std::string error;
  EXPECT_TRUE(mirror.IsValid(&error)) << error;
  const Scenario back = transcription::Mirrored(mirror);
  EXPECT_EQ(back.start.x, s.start.x);
  EXPECT_EQ(back.limits.trolley_force.min, s.limits.trolley_force.min);
  for (size_t i = 0; i < s.stacks.size(); ++i) EXPECT_EQ(back.stacks[i].from, s.stacks[i].from);
}

TEST(MirroredMove, TheSolverFrameOfALoadingMoveWithABoxIsTheMirroredFootprint) {
  Scenario s = PaperLoading();
  s.container = Container{0.1, 0.1};
  const transcription::SolverFrame frame(s);
  EXPECT_TRUE(frame.mirrored());
  EXPECT_LT(frame.scenario().start.x, frame.scenario().end.x);
  EXPECT_FALSE(frame.scenario().container.has_value());
  const std::vector<Stack> expected = transcription::Mirrored(s).FootprintStacks();
  ASSERT_EQ(frame.scenario().stacks.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(frame.scenario().stacks[i].from, expected[i].from);
    EXPECT_EQ(frame.scenario().stacks[i].to, expected[i].to);
  }
  EXPECT_FALSE(transcription::SolverFrame(PaperScenario(kSpatialPhases)).mirrored());
}

TEST(MirroredMove, ThePaperReflectedGivesTheSameOptimumAndTheReflectedTrajectory) {
  const Pair& p = Solved();
  ASSERT_TRUE(p.unloading.summary.converged()) << p.unloading.summary.FullReport();
  ASSERT_TRUE(p.loading.summary.converged()) << p.loading.summary.FullReport();
  EXPECT_NEAR(p.loading.summary.objective, p.unloading.summary.objective, 1e-7);
  EXPECT_NEAR(p.loading.final_time, p.unloading.final_time, 1e-7);
  EXPECT_NEAR(p.loading.energy_trolley, p.unloading.energy_trolley, 1e-7);
  EXPECT_NEAR(p.loading.energy_hoist, p.unloading.energy_hoist, 1e-7);
  ASSERT_EQ(p.loading.trajectory.size(), p.unloading.trajectory.size());
  for (size_t i = 0; i < p.loading.trajectory.size(); ++i) {
    const TrajectoryPoint &a = p.unloading.trajectory[i], &b = p.loading.trajectory[i];
    SCOPED_TRACE(::testing::Message() << "point " << i << " at x_p " << b.x_p);
    EXPECT_NEAR(b.x_p, 1.0 - a.x_p, 1e-12);
    EXPECT_NEAR(b.t, a.t, 1e-5);
    EXPECT_NEAR(b.dx_p, -a.dx_p, 1e-5);  // signed: negative, toward -x
    EXPECT_LE(b.dx_p, 1e-12);
    EXPECT_NEAR(b.y_p, a.y_p, 1e-5);
    EXPECT_NEAR(b.l, a.l, 1e-5);
    EXPECT_NEAR(b.theta, -a.theta, 1e-5);
    EXPECT_NEAR(b.dtheta, -a.dtheta, 1e-4);
    EXPECT_NEAR(b.F_T, -a.F_T, 1e-4);
    EXPECT_NEAR(b.F_H, a.F_H, 1e-4);
    EXPECT_NEAR(b.P_T, a.P_T, 1e-4);  // power does not care which way
    EXPECT_NEAR(b.E_T + b.E_H, a.E_T + a.E_H, 1e-6);
    EXPECT_EQ(b.stack_height, a.stack_height);
    EXPECT_NEAR(b.clearance, a.clearance, 1e-5);
  }
  EXPECT_EQ(p.loading.trajectory.front().x_p, 1.0);
  EXPECT_EQ(p.loading.trajectory.back().x_p, 0.0);
}

TEST(MirroredMove, TheReplayRunsTheLoadingMoveAndVerifiesItTheSameWay) {
  const Pair& p = Solved();
  ASSERT_TRUE(p.loading.summary.converged());
  const Verification a = Verify(p.unloading), b = Verify(p.loading);
  ASSERT_TRUE(a.open_loop.replayed && b.open_loop.replayed) << b.reason;
  EXPECT_EQ(b.open_loop.hits_stack, a.open_loop.hits_stack);
  EXPECT_NEAR(b.open_loop.clearance, a.open_loop.clearance, 1e-5);
  EXPECT_NEAR(b.open_loop.clearance_x, 1.0 - a.open_loop.clearance_x, 1e-5);
  EXPECT_NEAR(b.polynomial_clearance, a.polynomial_clearance, 1e-6);
  EXPECT_NEAR(b.open_loop.end_position_error, -a.open_loop.end_position_error, 1e-5);
  EXPECT_NEAR(b.open_loop.end_speed_error, -a.open_loop.end_speed_error, 1e-5);
  EXPECT_NEAR(b.open_loop.end_depth_error, a.open_loop.end_depth_error, 1e-5);
  EXPECT_NEAR(b.open_loop.end_sway_error, -a.open_loop.end_sway_error, 1e-5);
  EXPECT_NEAR(b.open_loop.end_sway_rate_error, -a.open_loop.end_sway_rate_error, 1e-4);
  EXPECT_NEAR(b.open_loop.energy, a.open_loop.energy, 1e-5);
  EXPECT_NEAR(b.polynomial_energy, a.polynomial_energy, 1e-6);
  EXPECT_LT(b.max_collocation_defect, 1e-5);
  // The replay starts at the user's start and ends near the user's end: it ran toward -x.
  EXPECT_LT(std::fabs(b.open_loop.end_position_error), 0.01);
  // The drive replay tracks the mirrored references: the trolley speed and sway flip too.
  const ReplayMeasures &da = a.drive.measures, &db = b.drive.measures;
  ASSERT_TRUE(da.replayed && db.replayed) << b.reason;
  EXPECT_EQ(b.verified(), a.verified());
  EXPECT_NEAR(db.clearance, da.clearance, 1e-5);
  EXPECT_NEAR(db.clearance_x, 1.0 - da.clearance_x, 1e-5);
  EXPECT_NEAR(db.end_position_error, -da.end_position_error, 1e-5);
  EXPECT_NEAR(db.end_sway_error, -da.end_sway_error, 1e-5);
  EXPECT_NEAR(db.deviation.trolley_speed, da.deviation.trolley_speed, 1e-5);
  EXPECT_NEAR(db.energy, da.energy, 1e-5);
  EXPECT_LT(db.deviation.trolley_speed, a.open_loop.deviation.trolley_speed);
}

TEST(MirroredMove, AWrittenLoadingMoveReadsBackAndWarmStarts) {
  const Pair& p = Solved();
  ASSERT_TRUE(p.loading.summary.converged());
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("stsopt_loading_" + std::to_string(getpid())))
          .string();
  std::string error;
  ASSERT_TRUE(WriteSolution(dir, p.loading, &error)) << error;
  Solution read;
  ASSERT_TRUE(ReadSolution(dir, &read, &error)) << error;
  std::filesystem::remove_all(dir);
  ASSERT_EQ(read.trajectory.size(), p.loading.trajectory.size());
  EXPECT_EQ(read.trajectory[5].x_p, p.loading.trajectory[5].x_p);
  EXPECT_EQ(read.trajectory[5].F_T, p.loading.trajectory[5].F_T);
  // The stored NLP point is the solver's: it warm-starts the same move at once.
  const Solution warm = Solve(PaperLoading(), SolveOptions{}, &read.iterate);
  ASSERT_TRUE(warm.summary.converged()) << warm.summary.FullReport();
  EXPECT_LT(warm.summary.iterations, 20);
  EXPECT_NEAR(warm.summary.objective, p.loading.summary.objective, 1e-7);
}

}  // namespace
}  // namespace stsopt
