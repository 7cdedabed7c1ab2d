// The random-scenario generator (random_scenarios.h) without solving: every seed gives a
// scenario that validates, reads back unchanged from its file and builds a transcription with
// no grid conflict (the exit-2 checks Solve makes before IPOPT), the same seed gives the same
// scenario, and the seeds cover what the study is meant to cover.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "random_scenarios.h"
#include "stsopt/io.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"

namespace stsopt {
namespace {

constexpr int kSeeds = 300;

TEST(RandomScenarios, EverySeedValidatesReadsBackAndBuildsWithoutAGridConflict) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Scenario scenario = testing::RandomScenario(seed);
    std::string error;
    ASSERT_TRUE(scenario.IsValid(&error)) << "seed " << seed << ": " << error;
    const std::string json = ScenarioToJson(scenario);
    Scenario read;
    ASSERT_TRUE(ParseScenario(json, &read, &error)) << "seed " << seed << ": " << error;
    EXPECT_EQ(ScenarioToJson(read), json) << "seed " << seed;
    const transcription::SolverFrame frame(scenario);
    const transcription::CollocationProblem problem(frame.scenario());
    EXPECT_EQ(problem.grid_conflict(), "") << "seed " << seed << ": " << json;
  }
}

TEST(RandomScenarios, TheSameSeedGivesTheSameScenarioAndAnotherSeedAnother) {
  for (int seed : {1, 2, 77, 1000003}) {
    EXPECT_EQ(ScenarioToJson(testing::RandomScenario(seed)),
              ScenarioToJson(testing::RandomScenario(seed)));
    EXPECT_NE(ScenarioToJson(testing::RandomScenario(seed)),
              ScenarioToJson(testing::RandomScenario(seed + 1)));
  }
}

// Feasible by construction, checked on the numbers themselves rather than through IsValid: a
// corridor of at least 5 % of the rail height above every stack, forces beyond what gravity
// needs, rest points on or above their stacks, and an objective block at the real scale.
TEST(RandomScenarios, EveryScenarioHasItsCorridorForcesAndScales) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Scenario s = testing::RandomScenario(seed);
    const double h = s.rail_height;
    for (const Stack& stack : s.stacks) {
      EXPECT_GE(h - stack.height - s.limits.clearance - s.limits.min_depth, 0.05 * h - 1e-12)
          << "seed " << seed;
    }
    EXPECT_GT(s.limits.hoist_force.max, s.crane.payload_mass * s.crane.gravity) << seed;
    EXPECT_LT(s.limits.trolley_force.min, 0.0) << seed;
    EXPECT_GT(s.limits.trolley_force.max, 0.0) << seed;
    for (const RestPoint* point : {&s.start, &s.end}) {
      EXPECT_LE(point->depth, h - s.StackHeightAt(point->x) + 1e-12) << seed;
      EXPECT_GE(point->MoveDepth(), s.limits.min_depth) << seed;
    }
    const bool real = s.name.rfind("random-real-", 0) == 0;
    EXPECT_EQ(s.name, testing::RandomScenarioName(seed, real));
    EXPECT_EQ(real, s.rail_height > 10.0) << seed;
    EXPECT_EQ(real, s.objective.time_scale != 1.0 && s.objective.energy_scale > 1e5) << seed;
  }
}

TEST(RandomScenarios, TheSeedsCoverBothScalesBothDirectionsContainersLiftsAndPhases) {
  int real = 0, loading = 0, containers = 0, lifts = 0, spatial = 0, clearances = 0;
  int speed_limits = 0, no_stacks = 0;
  size_t most_stacks = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Scenario s = testing::RandomScenario(seed);
    real += s.rail_height > 10.0;
    loading += s.IsLoadingMove();
    containers += s.container.has_value();
    lifts += s.start.vertical_travel > 0 || s.end.vertical_travel > 0;
    spatial += s.discretization.phases == kSpatialPhases;
    clearances += s.limits.clearance > 0;
    speed_limits += s.limits.trolley_speed.has_value() || s.limits.hoist_speed.has_value();
    no_stacks += s.stacks.empty();
    most_stacks = std::max(most_stacks, s.stacks.size());
  }
  // About half of each, or a quarter to a third for the rarer choices.
  for (int count : {real, loading}) {
    EXPECT_GT(count, kSeeds / 3);
    EXPECT_LT(count, 2 * kSeeds / 3);
  }
  for (int count : {containers, lifts, spatial, clearances, speed_limits}) {
    EXPECT_GT(count, kSeeds / 10);
    EXPECT_LT(count, 9 * kSeeds / 10);
  }
  EXPECT_GT(no_stacks, 0);
  EXPECT_GE(most_stacks, 12u);
}

TEST(RandomScenarios, AScaleAskedForIsTheScaleGiven) {
  for (int seed = 1; seed <= 20; ++seed) {
    EXPECT_LT(testing::RandomScenario(seed, testing::RandomScale::kLab).rail_height, 1.5);
    EXPECT_GT(testing::RandomScenario(seed, testing::RandomScale::kReal).rail_height, 30.0);
  }
}

}  // namespace
}  // namespace stsopt
