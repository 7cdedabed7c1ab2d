// A few random lab-scale scenarios (random_scenarios.h) solved cold through the library, as the
// random-scenario study does at scale with the CLI (README, "Robustness checks"): each either
// converges and is verified by the drive replay, or fails with IPOPT's status and a diagnosis.
// A converged plan that is not verified, or a failure without a word of why, fails the test.
#include <gtest/gtest.h>

#include <string>

#include "random_scenarios.h"
#include "stsopt/io.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {
namespace {

class RandomLabScenario : public ::testing::TestWithParam<int> {};

TEST_P(RandomLabScenario, ConvergesAndVerifiesOrSaysWhyNot) {
  const Scenario scenario = testing::RandomScenario(GetParam(), testing::RandomScale::kLab);
  const Solution solution = Solve(scenario, SolveOptions{});
  const SolveSummary& summary = solution.summary;
  if (!summary.converged()) {
    EXPECT_NE(summary.status, SolveStatus::kInvalidInput) << summary.message;
    EXPECT_FALSE(summary.solver_status.empty());
    EXPECT_FALSE(summary.message.empty()) << summary.solver_status;
    return;
  }
  const Verification verification = Verify(solution);
  EXPECT_TRUE(verification.verified()) << VerificationReport(verification) << "\n"
                                       << ScenarioToJson(scenario);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomLabScenario, ::testing::Values(1, 2, 3, 4));

}  // namespace
}  // namespace stsopt
