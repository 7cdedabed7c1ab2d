// A replay that sets a box down on a stack top may end a hair into it (issue 9): within
// LandingAllowance of the rest depth, over the surface the box rests on, that is a landing;
// anywhere else, or deeper, it is a hit. Checked on constructed samples against the stack
// heights themselves.
#include <gtest/gtest.h>

#include <vector>

#include "model/crane_model.h"
#include "stsopt/scenario.h"
#include "stsopt/verify.h"
#include "verify/clearance.h"

namespace stsopt {
namespace {

// The paper's stacks, but the move ends on the top of the last one (0.75 - 0.30 = 0.45 deep);
// the 0.55 m stack on [0.7, 0.9] leaves 0.2 m.
Scenario SetDownOnAStack() {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.end.depth = scenario.rail_height - scenario.stacks.back().height;
  return scenario;
}

ReplaySample At(double t, double x_p, double depth) {
  ReplaySample sample;
  sample.t = t;
  sample.state[model::kPosition] = x_p;
  sample.state[model::kDepth] = depth;
  return sample;
}

TEST(LandingClearance, TheAllowanceIsATenThousandthOfTheMove) {
  EXPECT_DOUBLE_EQ(LandingAllowance(SetDownOnAStack()), 1e-4);  // travel 1 m, rail 0.75 m
}

TEST(LandingClearance, EndingAHairIntoTheStackItIsSetDownOnIsTouchingIt) {
  const Scenario scenario = SetDownOnAStack();
  const double hair = 0.5 * LandingAllowance(scenario);
  // 5 cm over the last stack, then down onto it, 2 mm off in x.
  const std::vector<ReplaySample> samples = {At(0.0, 0.95, 0.40),
                                            At(1.0, 0.998, scenario.end.depth + hair)};
  const Clearance clearance = ReplayClearance(scenario, samples);
  EXPECT_EQ(clearance.value, 0.0);
  EXPECT_EQ(clearance.t, 1.0);
}

TEST(LandingClearance, DeeperThanTheAllowanceOrIntoAnotherStackIsAHit) {
  const Scenario scenario = SetDownOnAStack();
  const double allowance = LandingAllowance(scenario);
  const double deeper = 2.0 * allowance;
  Clearance clearance = ReplayClearance(
      scenario, {At(0.0, 0.95, 0.40), At(1.0, 0.998, scenario.end.depth + deeper)});
  EXPECT_NEAR(clearance.value, -deeper, 1e-15);
  // The same hair into the 0.55 m stack, which no rest point sits on.
  const double over_the_high_stack = scenario.rail_height - 0.55;
  clearance = ReplayClearance(scenario, {At(0.0, 0.8, over_the_high_stack + 0.5 * allowance)});
  EXPECT_NEAR(clearance.value, -0.5 * allowance, 1e-15);
  // The paper's own end rests 0.15 m above its stack: no landing there to allow for.
  Scenario paper = PaperScenario(kSpatialPhases);
  clearance = ReplayClearance(paper, {At(0.0, 0.998, 0.45 + 0.5 * allowance)});
  EXPECT_NEAR(clearance.value, -0.5 * allowance, 1e-15);
}

}  // namespace
}  // namespace stsopt
