// discretization.max_interval_periods: read, refused out of range, written back; in the NLP it
// binds (checked by the verification's own measure of the plan, 2 pi sqrt(l / g) at each
// interval's shorter rope), the solve counts the intervals at it, and without it the NLP is
// the paper's.
#include <gtest/gtest.h>

#include <string>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"

namespace stsopt {
namespace {

std::string PaperWithDiscretization(const std::string& discretization) {
  std::string json = ScenarioToJson(PaperScenario(kSpatialPhases));
  const std::string key = "\"discretization\": {";
  const size_t at = json.find(key);
  EXPECT_NE(at, std::string::npos);
  return json.insert(at + key.size(), discretization + ",");
}

TEST(ResolutionBound, IsReadAndWrittenBackAndAbsentByDefault) {
  EXPECT_FALSE(PaperScenario().discretization.max_interval_periods.has_value());
  Scenario read;
  std::string error;
  ASSERT_TRUE(ParseScenario(PaperWithDiscretization("\"max_interval_periods\": 0.5"), &read,
                            &error))
      << error;
  ASSERT_TRUE(read.discretization.max_interval_periods.has_value());
  EXPECT_EQ(*read.discretization.max_interval_periods, 0.5);
  Scenario again;
  ASSERT_TRUE(ParseScenario(ScenarioToJson(read), &again, &error)) << error;
  EXPECT_EQ(again.discretization.max_interval_periods, read.discretization.max_interval_periods);
  ASSERT_TRUE(ParseScenario(ScenarioToJson(PaperScenario()), &again, &error)) << error;
  EXPECT_FALSE(again.discretization.max_interval_periods.has_value());
}

TEST(ResolutionBound, OutOfRangeIsRefusedNamingTheField) {
  for (const char* value : {"0", "-0.5", "1.5", "\"half\""}) {
    Scenario read;
    std::string error;
    EXPECT_FALSE(ParseScenario(
        PaperWithDiscretization(std::string("\"max_interval_periods\": ") + value), &read,
        &error))
        << value;
    EXPECT_NE(error.find("discretization.max_interval_periods"), std::string::npos) << error;
  }
}

TEST(ResolutionBound, AddsOneRowPerIntervalAndNothingElse) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  const transcription::CollocationProblem without(scenario);
  scenario.discretization.max_interval_periods = 0.5;
  const transcription::CollocationProblem with(scenario);
  EXPECT_EQ(with.num_variables(), without.num_variables());
  EXPECT_EQ(with.num_constraints(),
            without.num_constraints() + scenario.discretization.intervals);
}

// The 40 t case (with its objective scales) on a coarse grid at alpha 0.1: its longest interval
// lasts 0.17 sway periods unbounded (measured); a bound of 0.12 cuts it and costs objective.
TEST(ResolutionBound, BindsAndHoldsOnThePlanTheVerificationMeasures) {
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(LoadScenario(STSOPT_SOURCE_DIR "/tests/data/real40t.json", &scenario, &error))
      << error;
  scenario.discretization.intervals = 12;
  scenario.discretization.time_intervals = 4;
  scenario.alpha = 0.1;
  const Solution free = Solve(scenario, SolveOptions{});
  ASSERT_EQ(free.summary.status, SolveStatus::kConverged) << free.summary.message;
  constexpr double kBound = 0.12;
  ASSERT_GT(Verify(free).resolution.periods(), 1.2 * kBound);  // else the bound would not bind
  EXPECT_EQ(free.intervals_at_resolution_bound, 0);

  scenario.discretization.max_interval_periods = kBound;
  const Solution bounded = Solve(scenario, SolveOptions{});
  ASSERT_EQ(bounded.summary.status, SolveStatus::kConverged) << bounded.summary.message;
  EXPECT_GT(bounded.intervals_at_resolution_bound, 0);
  // The verification measures at the shorter end rope, the bound at the middle one: a few per
  // cent apart.
  const double bounded_periods = Verify(bounded).resolution.periods();
  EXPECT_LT(bounded_periods, 1.05 * kBound);
  EXPECT_GT(bounded_periods, 0.95 * kBound);
  EXPECT_GT(bounded.summary.objective, free.summary.objective);
  EXPECT_NE(ResultReport(bounded).find("resolution"), std::string::npos);
  EXPECT_EQ(ResultReport(free).find("resolution"), std::string::npos);
}

}  // namespace
}  // namespace stsopt
