// The built-in real-scale scenarios: they load and validate, and a cold solve converges within
// issue 8's 300 iterations with every collocation defect below 1e-6 in the NLP's units.
#include <gtest/gtest.h>

#include <string>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "transcription/characteristic_scales.h"
#include "transcription/initial_guess.h"

namespace stsopt {
namespace {

TEST(Presets, EveryBuiltInScenarioLoadsAndValidates) {
  const std::vector<std::string> names = BuiltInScenarioNames();
  ASSERT_GE(names.size(), 3u);  // the paper and at least two real cranes
  for (const std::string& name : names) {
    Scenario scenario;
    std::string error;
    EXPECT_TRUE(LoadScenario(name, &scenario, &error)) << name << ": " << error;
    EXPECT_EQ(scenario.name, name);
  }
}

TEST(Presets, RealCranesSolveColdWithinTheIterationBudgetAndSmallScaledDefects) {
  for (const char* name : {"megamax-load", "post-panamax-discharge"}) {
    Scenario scenario;
    std::string error;
    ASSERT_TRUE(LoadScenario(name, &scenario, &error)) << error;
    const Solution solution = Solve(scenario, SolveOptions{});
    ASSERT_TRUE(solution.summary.converged()) << name << ": " << solution.summary.FullReport();
    EXPECT_LE(solution.summary.iterations, 300) << name;
    // A real move: tens of seconds, kWh, not the laboratory's seconds and joules.
    EXPECT_GT(solution.final_time, 15.0) << name;
    EXPECT_LT(solution.final_time, 120.0) << name;
    const Verification verification = Verify(solution);
    const transcription::CharacteristicScales units = transcription::CharacteristicScalesOf(
        scenario, transcription::EstimatedTransferTime(scenario));
    for (int i = 0; i < model::kNumSpatialStates; ++i)
      EXPECT_LT(verification.collocation_defect[i] * units.time / units.State(i), 1e-6)
          << name << ": state " << i;
  }
}

}  // namespace
}  // namespace stsopt
