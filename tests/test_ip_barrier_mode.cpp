// The barrier parameter's modes of stage-ipm (ip_algorithm/barrier_update.h, BarrierMode):
// the monotone rule's mu sequence worked out by hand, the adaptive rule's switch to the fixed
// mode when the KKT error stalls and back when the barrier problem is solved, and the probing
// rule's bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ip_algorithm/barrier_update.h"

namespace stsopt::ip_algorithm {
namespace {

// The iterate's mean complementarity at every update, where the fixed mode starts mu.
constexpr double kAverage = 0.1;

constexpr double kTolerance = 1e-8, kComplementarityTolerance = 1e-10;
// min(1e-8, 1e-10) / (kappa_epsilon + 1)
constexpr double kFloor = 1e-10 / 11;

// The monotone rule with the barrier problem always solved: mu falls as
// max(floor, min(0.2 mu, mu^1.5)) within one update down to the floor, 0.1, 0.02, 0.02^1.5 ...
TEST(BarrierMode, MonotoneRuleFallsToTheFloorWhileSolved) {
  BarrierMode mode;
  mode.Start(false, kTolerance, kComplementarityTolerance, 0.1, 0.1);
  EXPECT_FALSE(mode.free());
  std::vector<double> tried;
  double mu = 0.1;
  const auto solved = [&](double m) {
    tried.push_back(m);
    return 0.0;
  };
  EXPECT_TRUE(mode.Update(1.0, kAverage, solved, &mu));
  EXPECT_EQ(mu, kFloor);
  std::vector<double> expected = {0.1};
  while (expected.back() > kFloor) {
    const double m = expected.back();
    expected.push_back(std::max(kFloor, std::min(0.2 * m, std::pow(m, 1.5))));
  }
  EXPECT_EQ(tried, expected);
  ASSERT_GE(tried.size(), 3u);
  EXPECT_DOUBLE_EQ(tried[1], 0.02);
  EXPECT_DOUBLE_EQ(tried[2], std::pow(0.02, 1.5));
}

// Solved to kappa_epsilon mu = 1 at mu = 0.1 (error 0.5) but not at 0.02 (0.5 > 0.2): one step.
// Unsolved: mu stays, unless a tiny step ended the barrier problem (one step, then not again).
TEST(BarrierMode, MonotoneRuleStepsOnlyWhileTheBarrierProblemIsSolved) {
  BarrierMode mode;
  mode.Start(false, kTolerance, kComplementarityTolerance, 0.1, 0.1);
  const auto error = [](double) { return 0.5; };
  double mu = 0.1;
  EXPECT_TRUE(mode.Update(1.0, kAverage, error, &mu));
  EXPECT_DOUBLE_EQ(mu, 0.02);
  EXPECT_FALSE(mode.Update(1.0, kAverage, error, &mu));
  EXPECT_DOUBLE_EQ(mu, 0.02);
  mode.EndBarrierProblem();
  EXPECT_TRUE(mode.Update(1.0, kAverage, error, &mu));
  EXPECT_DOUBLE_EQ(mu, std::pow(0.02, 1.5));  // below 0.2 0.02; 0.5 > 10 mu stops it there
  EXPECT_FALSE(mode.Update(1.0, kAverage, error, &mu));
}

// The adaptive rule starts free and stays free while each KKT error is at most 0.9999 of the
// largest of the last four; the fifth equal one is no progress: mu is fixed at 0.8 of the
// mean complementarity (0.08), and held while its barrier problem is unsolved (error 1 > 10
// mu); solved (error 0.8 <= 0.8), the free mode resumes with mu as it is and a fresh memory.
TEST(BarrierMode, AdaptiveRuleFixesMuWhenTheKktErrorStalls) {
  BarrierMode mode;
  mode.Start(true, kTolerance, kComplementarityTolerance, 0.1, 0.1);
  EXPECT_TRUE(mode.free());
  double mu = 0.1;
  int asked = 0;
  const auto unsolved = [&](double) { ++asked; return 1.0; };
  for (int k = 0; k < 4; ++k) {
    EXPECT_FALSE(mode.Update(3.0, kAverage, unsolved, &mu));
    EXPECT_TRUE(mode.free());
  }
  // 3 > 0.9999 max(3, 3, 3, 3): no progress.
  EXPECT_TRUE(mode.Update(3.0, kAverage, unsolved, &mu));
  EXPECT_FALSE(mode.free());
  EXPECT_DOUBLE_EQ(mu, 0.08);
  EXPECT_EQ(asked, 1);  // the free mode never asks for the barrier problem's error
  EXPECT_FALSE(mode.Update(3.0, kAverage, unsolved, &mu));
  EXPECT_FALSE(mode.free());
  EXPECT_FALSE(mode.Update(3.0, kAverage, [](double m) { return 10 * m; }, &mu));
  EXPECT_TRUE(mode.free());
  EXPECT_DOUBLE_EQ(mu, 0.08);
  // A fresh memory: four more stalled errors are taken before it fixes mu again.
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(mode.Update(3.0, kAverage, unsolved, &mu));
  EXPECT_TRUE(mode.free());
  EXPECT_TRUE(mode.Update(3.0, kAverage, unsolved, &mu));
  EXPECT_FALSE(mode.free());
}

// Progress is measured against the largest of the last four only: 10, 1, 1, 1, then 1.0 is
// below 0.9999 10 (free), but the next 1.0 is measured against 1, 1, 1, 1 (fixed).
TEST(BarrierMode, AdaptiveRuleRemembersTheLastFourKktErrors) {
  BarrierMode mode;
  mode.Start(true, kTolerance, kComplementarityTolerance, 0.1, 0.1);
  double mu = 0.1;
  const auto unsolved = [](double) { return 1.0; };
  for (double e : {10.0, 1.0, 1.0, 1.0, 1.0}) mode.Update(e, kAverage, unsolved, &mu);
  EXPECT_TRUE(mode.free());
  mode.Update(1.0, kAverage, unsolved, &mu);
  EXPECT_FALSE(mode.free());
}

// The probing rule's mu = min(100, (affine / average)^3) average, within [floor, 1e3 max(mu,
// mean complementarity at the start)] = [1e-10 / 11, 1e3 0.2].
TEST(BarrierMode, ProbedMuKeepsTheSolveBounds) {
  BarrierMode mode;
  mode.Start(true, kTolerance, kComplementarityTolerance, 0.1, 0.2);
  EXPECT_DOUBLE_EQ(mode.Probed(2, 1), 0.25);        // (1/2)^3 2
  EXPECT_DOUBLE_EQ(mode.Probed(1, 10), 100);        // sigma capped at 100
  EXPECT_DOUBLE_EQ(mode.Probed(10, 10), 10);
  EXPECT_DOUBLE_EQ(mode.Probed(3, 30), 200);        // 100 3 = 300, capped at 200
  EXPECT_DOUBLE_EQ(mode.Probed(1, 0), kFloor);
}

}  // namespace
}  // namespace stsopt::ip_algorithm
