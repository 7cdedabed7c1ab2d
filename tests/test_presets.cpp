// The built-in real-scale scenarios: they load and validate, and a cold solve at each preset's
// own (default) discretization converges within issue 8's 300 iterations with every collocation
// defect below 1e-6 in the NLP's units, and is verified to issue 9's bar: the drive replay ends
// within 1 cm of the target and 1 cm/s of rest, and clears every stack by the clearance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
    Replay replay;  // the drive replay that decides, for the clearance check below
    const Verification verification = Verify(solution, {}, &replay);
    const transcription::CharacteristicScales units = transcription::CharacteristicScalesOf(
        scenario, transcription::EstimatedTransferTime(scenario));
    for (int i = 0; i < model::kNumSpatialStates; ++i)
      EXPECT_LT(verification.collocation_defect[i] * units.time / units.State(i), 1e-6)
          << name << ": state " << i;

    EXPECT_EQ(scenario.discretization.phases, kTimedEndsPhases) << name;
    EXPECT_TRUE(verification.verified()) << name << ": " << VerificationReport(verification);
    const ReplayMeasures& drive = verification.drive.measures;
    EXPECT_LT(std::fabs(drive.end_position_error), 0.01) << name;
    EXPECT_LT(std::fabs(drive.end_depth_error), 0.01) << name;
    EXPECT_LT(std::fabs(drive.end_speed_error), 0.01) << name;
    EXPECT_LT(std::fabs(drive.end_depth_rate_error), 0.01) << name;
    EXPECT_LT(std::fabs(drive.end_rope_rate_error), 0.01) << name;
    EXPECT_LT(std::fabs(scenario.end.depth * drive.end_sway_rate_error), 0.01) << name;
    // Away from the vertical lift-off and set-down (trolley still over a rest point, on or just
    // above the stack it rests on) every sample keeps the clearance, less 1 cm of tracking.
    ASSERT_TRUE(replay.completed) << name << ": " << replay.failure;
    const Scenario profile = scenario.PointPayload();
    double worst = std::numeric_limits<double>::infinity();
    for (const ReplaySample& sample : replay.samples) {
      const double x_p = sample.state[model::kPosition];
      if (std::fabs(x_p - scenario.start.x) < 0.01 || std::fabs(x_p - scenario.end.x) < 0.01)
        continue;
      worst = std::min(worst, profile.MaxDepthAt(x_p) - sample.state[model::kDepth]);
    }
    EXPECT_GT(worst, scenario.limits.clearance - 0.01) << name;
  }
}

}  // namespace
}  // namespace stsopt
