// The container's width: the dilated stack profile against its closed form, a solve in which the
// footprint binds, and the verification's clearance with the footprint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/crane_model.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {
namespace {

Scenario Travel(double from, double to, std::vector<Stack> stacks, double width) {
  Scenario s;
  s.start.x = from;
  s.end.x = to;
  s.stacks = std::move(stacks);
  if (width > 0) s.container = Container{width, 0.1};
  return s;
}

void ExpectStacks(const std::vector<Stack>& got, const std::vector<Stack>& expected) {
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "stack " << i);
    EXPECT_NEAR(got[i].from, expected[i].from, 1e-12);
    EXPECT_NEAR(got[i].to, expected[i].to, 1e-12);
    EXPECT_EQ(got[i].height, expected[i].height);
  }
}

// max s over [x - w/2, x + w/2], straight from the definition: the stacks (closed) that the
// closed window meets.
double HighestUnderFootprint(const Scenario& s, double x) {
  const double r = 0.5 * s.container->width;
  double height = 0.0;
  for (const Stack& stack : s.stacks)
    if (stack.from <= x + r && stack.to >= x - r) height = std::max(height, stack.height);
  return height;
}

TEST(FootprintStacks, WithoutAContainerAreTheStacksThemselves) {
  const Scenario paper = PaperScenario(kSpatialPhases);
  ExpectStacks(paper.FootprintStacks(), paper.stacks);
  EXPECT_FALSE(paper.PointPayload().container.has_value());
}

TEST(FootprintStacks, WidenEachStackByHalfTheWidthOnBothSides) {
  ExpectStacks(Travel(0, 10, {{2, 3, 0.3}}, 1.0).FootprintStacks(), {{1.5, 3.5, 0.3}});
}

TEST(FootprintStacks, TheHigherStackTakesTheOverlap) {
  // Widened: [1.5, 3.5] at 0.2 and [3.1, 4.5] at 0.3.
  ExpectStacks(Travel(0, 10, {{2, 3, 0.2}, {3.6, 4, 0.3}}, 1.0).FootprintStacks(),
               {{1.5, 3.1, 0.2}, {3.1, 4.5, 0.3}});
  // The higher one first: [1.5, 3.5] at 0.3 over [2.7, 5.5] at 0.2.
  ExpectStacks(Travel(0, 10, {{2, 3, 0.3}, {3.2, 5, 0.2}}, 1.0).FootprintStacks(),
               {{1.5, 3.5, 0.3}, {3.5, 5.5, 0.2}});
}

TEST(FootprintStacks, TouchingOrCloseStacksOfOneHeightMergeAndANarrowDipVanishes) {
  ExpectStacks(Travel(0, 10, {{2, 3, 0.3}, {3, 4, 0.3}}, 1.0).FootprintStacks(),
               {{1.5, 4.5, 0.3}});
  // A gap of 0.5 under a 1 m box is no gap.
  ExpectStacks(Travel(0, 10, {{2, 3, 0.3}, {3.5, 4, 0.3}}, 1.0).FootprintStacks(),
               {{1.5, 4.5, 0.3}});
  ExpectStacks(Travel(0, 10, {{2, 3, 0.3}, {3.2, 3.4, 0.1}, {3.6, 5, 0.3}}, 1.0).FootprintStacks(),
               {{1.5, 5.5, 0.3}});
  // A gap wider than the box stays, narrowed by the width.
  ExpectStacks(Travel(0, 10, {{2, 3, 0.3}, {4.5, 5, 0.3}}, 1.0).FootprintStacks(),
               {{1.5, 3.5, 0.3}, {4.0, 5.5, 0.3}});
}

TEST(FootprintStacks, AreClippedToTheTravelEitherWay) {
  ExpectStacks(Travel(0, 10, {{0, 1, 0.3}, {9.5, 10, 0.2}}, 1.0).FootprintStacks(),
               {{0, 1.5, 0.3}, {9, 10, 0.2}});
  ExpectStacks(Travel(10, 0, {{0, 1, 0.3}, {9.5, 10, 0.2}}, 1.0).FootprintStacks(),
               {{0, 1.5, 0.3}, {9, 10, 0.2}});
}

TEST(FootprintStacks, GiveTheHighestStackUnderTheFootprintEverywhere) {
  // The paper's rising profile and its drop at 0.9, for several widths, sampled densely and on
  // every edge (where closed stacks make the higher one count).
  for (double width : {0.03, 0.1, 0.25, 0.45}) {
    SCOPED_TRACE(::testing::Message() << "width " << width);
    Scenario s = PaperScenario(kSpatialPhases);
    s.container = Container{width, 0.1};
    const Scenario point = s.PointPayload();
    std::vector<double> xs;
    for (int i = 0; i <= 2000; ++i) xs.push_back(i / 2000.0);
    for (const Stack& stack : s.stacks)
      for (double edge : {stack.from - width / 2, stack.to + width / 2})
        if (edge >= 0 && edge <= 1) xs.push_back(edge);
    for (double x : xs)
      ASSERT_EQ(point.StackHeightAt(x), HighestUnderFootprint(s, x)) << "x = " << x;
    const std::vector<Stack> profile = point.stacks;
    for (size_t i = 1; i < profile.size(); ++i) EXPECT_LE(profile[i - 1].to, profile[i].from);
  }
}

// The paper with a 0.1 m container: the drop after the 0.55 stack moves from x = 0.9 to 0.95,
// so over (0.9, 0.95] the payload point has to stay at h - 0.55 = 0.2 or above, where the point
// payload already descends.
struct FootprintSolves {
  Solution point, box;
};

const FootprintSolves& PaperWithAndWithoutContainer() {
  static const FootprintSolves solves = [] {
    FootprintSolves s;
    s.point = Solve(PaperScenario(kSpatialPhases), SolveOptions{});
    Scenario boxed = PaperScenario(kSpatialPhases);
    boxed.container = Container{0.1, 0.1};
    s.box = Solve(boxed, SolveOptions{});
    return s;
  }();
  return solves;
}

TEST(FootprintSolve, TheBoxIsHeldAboveTheStackUntilItsWholeBottomIsPastIt) {
  const FootprintSolves& s = PaperWithAndWithoutContainer();
  ASSERT_TRUE(s.point.summary.converged()) << s.point.summary.FullReport();
  ASSERT_TRUE(s.box.summary.converged()) << s.box.summary.FullReport();
  const Scenario& boxed = s.box.scenario;
  const double h = boxed.rail_height;
  // Every point keeps the whole bottom clear: y_p <= h - max s under [x - w/2, x + w/2].
  for (const TrajectoryPoint& p : s.box.trajectory) {
    EXPECT_LE(p.y_p, h - HighestUnderFootprint(boxed, p.x_p) + 1e-7) << "x_p " << p.x_p;
    EXPECT_EQ(p.stack_height, HighestUnderFootprint(boxed, p.x_p)) << "x_p " << p.x_p;
  }
  // The bound binds at the moved edge, and the point payload goes well below it there.
  auto depth_at = [](const Solution& solution, double x) {
    for (const TrajectoryPoint& p : solution.trajectory)
      if (p.is_interval_end && std::fabs(p.x_p - x) < 1e-9) return p.y_p;
    ADD_FAILURE() << "no grid point at " << x;
    return 0.0;
  };
  EXPECT_NEAR(depth_at(s.box, 0.95), h - 0.55, 1e-7);
  EXPECT_GT(depth_at(s.point, 0.95), h - 0.55 + 0.05);
  for (double x : {0.91, 0.93}) EXPECT_LE(depth_at(s.box, x), h - 0.55 + 1e-7) << x;
  EXPECT_GT(s.box.summary.objective, s.point.summary.objective);
}

TEST(FootprintVerify, TheReplayIsMeasuredWithTheWholeBottom) {
  // The point payload's own solution, verified as if it carried a 0.1 m box: its replay at
  // x in (0.9, 0.95] is deep where the box's far edge is still over the 0.55 stack.
  const FootprintSolves& s = PaperWithAndWithoutContainer();
  ASSERT_TRUE(s.point.summary.converged());
  const Verification as_point = Verify(s.point);
  Solution carried = s.point;
  carried.scenario.container = Container{0.1, 0.1};
  const Verification as_box = Verify(carried);
  ASSERT_TRUE(as_point.open_loop.replayed && as_box.open_loop.replayed) << as_box.reason;

  // The same replay, measured independently at its samples against the footprint.
  const Replay replay = [&] {
    std::vector<double> times;
    std::vector<std::array<double, 2>> inputs;
    for (const TrajectoryPoint& p : s.point.trajectory) {
      if (!p.is_interval_end) continue;
      times.push_back(p.t);
      // The last node belongs to the last interval, whose inputs are in already.
      if (static_cast<int>(inputs.size()) == p.interval) inputs.push_back({p.F_T, p.F_H});
    }
    return ReplayInputs(carried.scenario, times, inputs);
  }();
  ASSERT_TRUE(replay.completed) << replay.failure;
  double worst = 1e9;
  for (const ReplaySample& sample : replay.samples) {
    const double x = sample.state[model::kPosition], y = sample.state[model::kDepth];
    worst = std::min(worst, carried.scenario.rail_height -
                                HighestUnderFootprint(carried.scenario, x) - y);
  }
  EXPECT_LT(worst, as_point.open_loop.clearance - 0.03);  // far deeper than the point's 13 mm
  EXPECT_LE(as_box.open_loop.clearance, worst + 1e-12);   // Verify also checks between samples
  EXPECT_NEAR(as_box.open_loop.clearance, worst, 2e-3);
  EXPECT_GT(as_box.open_loop.clearance_x, 0.9);
  EXPECT_LE(as_box.open_loop.clearance_x, 0.95 + 1e-9);
  EXPECT_TRUE(as_box.open_loop.hits_stack);
  // Along the collocation polynomials too.
  EXPECT_LT(as_box.polynomial_clearance, -0.03);
  EXPECT_GE(as_point.polynomial_clearance, -1e-6);
}

}  // namespace
}  // namespace stsopt
