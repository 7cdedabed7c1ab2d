// The likely cause and the suggestion a failed solve's diagnosis ends with (failure_advice.h),
// from the scenario and the status alone: no solve.
#include <gtest/gtest.h>

#include <string>

#include "failure_advice.h"
#include "stsopt/scenario.h"

namespace stsopt {
namespace {

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(FailureAdvice, NoneForASolutionOrABadInput) {
  EXPECT_EQ(FailureAdvice(PaperScenario(), SolveStatus::kConverged, false), "");
  EXPECT_EQ(FailureAdvice(PaperScenario(), SolveStatus::kInvalidInput, false), "");
}

TEST(FailureAdvice, TheSpatialPhaseIsToldOfTimedEnds) {
  const std::string advice =
      FailureAdvice(PaperScenario(kSpatialPhases), SolveStatus::kTimeLimit, false);
  EXPECT_TRUE(Has(advice, "likely cause: the spatial phase")) << advice;
  EXPECT_TRUE(Has(advice, "--phases timed_ends")) << advice;
  EXPECT_FALSE(Has(FailureAdvice(PaperScenario(), SolveStatus::kTimeLimit, false), "spatial"));
}

TEST(FailureAdvice, ACraneWithoutObjectiveScalesIsToldOfTheBlock) {
  Scenario crane = PaperScenario();
  crane.rail_height = 45.0;
  crane.crane = {30000.0, 40000.0, 9.81};
  crane.start = {0.0, 30.0};
  crane.end = {50.0, 30.0};
  crane.stacks = {{10.0, 40.0, 10.0}};
  crane.limits.min_depth = 5.0;
  crane.limits.rope_length = {1.0, 45.0};
  crane.limits.trolley_force = {-6e4, 6e4};
  crane.limits.hoist_force = {0.0, 5.2e5};
  const std::string advice = FailureAdvice(crane, SolveStatus::kIterationLimit, false);
  EXPECT_TRUE(Has(advice, "no `objective` block at crane scale")) << advice;
  EXPECT_TRUE(Has(advice, "\"time_scale\"")) << advice;
  crane.objective = {60.0, 3.6e6, 0.0};
  EXPECT_FALSE(Has(FailureAdvice(crane, SolveStatus::kIterationLimit, false), "objective"));
}

// The paper's narrowest band: the 0.55 stack under a 0.75 rail less min_depth 0.15 and a 2 cm
// clearance leaves 0.03 m; the sway limit 0.1 rad gives 9.81 tan(0.1) = 0.984 m/s^2.
TEST(FailureAdvice, AnInfeasibleSolveNamesTheNarrowestCorridorAndTheSwayLimit) {
  Scenario paper = PaperScenario();
  paper.limits.clearance = 0.02;
  const std::string advice = FailureAdvice(paper, SolveStatus::kInfeasible, false);
  EXPECT_TRUE(Has(advice, "narrowest corridor is 0.03 m deep (over stacks[4]")) << advice;
  EXPECT_TRUE(Has(advice, "g tan(sway) = 0.984 m/s^2")) << advice;
  EXPECT_TRUE(Has(advice, "try a smaller limits.clearance")) << advice;
}

TEST(FailureAdvice, OtherwiseTheStartIsBlamedColdOrWarm) {
  const std::string cold = FailureAdvice(PaperScenario(), SolveStatus::kFailed, false);
  EXPECT_TRUE(Has(cold, "bound_mult_init_method=constant")) << cold;
  const std::string warm = FailureAdvice(PaperScenario(), SolveStatus::kFailed, true);
  EXPECT_TRUE(Has(warm, "try a cold start")) << warm;
}

}  // namespace
}  // namespace stsopt
