// The IPOPT backend's retry of a cold start it gave up on (solver/ipopt_cold_retry.cpp): on the
// paper with a 2 cm clearance the first cold run stops at a point of locally minimal
// infeasibility, and SolveWithIpopt then runs once more with constant bound multipliers and
// mumps_pivtol 1e-4, counting both runs. Each run is also made by hand here, with RunIpopt.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "nlp/scaled_problem.h"
#include "solver/ipopt_solver.h"
#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"

namespace stsopt {
namespace {

class ColdRetry : public ::testing::Test {
 protected:
  static Scenario TwoCentimetreClearance() {
    Scenario scenario = PaperScenario(kSpatialPhases);
    scenario.limits.clearance = 0.02;
    return scenario;
  }
  ColdRetry() : problem_(TwoCentimetreClearance()), scaled_(problem_, problem_.scaling()) {}

  const transcription::CollocationProblem problem_;
  const nlp::ScaledProblem scaled_;
};

TEST_F(ColdRetry, AGivenUpColdStartIsRetriedOnceAndBothRunsCount) {
  const solver::IpoptSettings settings;
  const solver::IpoptResult first = solver::RunIpopt(scaled_, settings, nullptr);
  ASSERT_EQ(first.status, SolveStatus::kInfeasible) << first.status_name;
  solver::IpoptSettings retry_settings = settings;
  retry_settings.options = {{"bound_mult_init_method", "constant"}, {"mumps_pivtol", "1e-4"}};
  const solver::IpoptResult second = solver::RunIpopt(scaled_, retry_settings, nullptr);
  ASSERT_EQ(second.status, SolveStatus::kConverged) << second.status_name;

  const solver::IpoptResult result = solver::SolveWithIpopt(scaled_, settings, nullptr);
  EXPECT_EQ(result.status, SolveStatus::kConverged) << result.message;
  EXPECT_EQ(result.iterations, first.iterations + second.iterations);
  EXPECT_EQ(result.objective, second.objective);
  EXPECT_NE(result.message.find("retried cold (bound_mult_init_method constant, mumps_pivtol "
                                "1e-4) after Infeasible_Problem_Detected"),
            std::string::npos)
      << result.message;
}

TEST_F(ColdRetry, AUserWhoChoseTheStartGetsTheOneRun) {
  solver::IpoptSettings settings;
  settings.options = {{"bound_mult_init_method", "mu-based"}};
  const solver::IpoptResult result = solver::SolveWithIpopt(scaled_, settings, nullptr);
  EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.status_name;
  EXPECT_EQ(result.message.find("retried"), std::string::npos) << result.message;
  EXPECT_EQ(result.iterations, solver::RunIpopt(scaled_, settings, nullptr).iterations);
}


// Random scenario seed 11 of the random-scenario study (tests/random_scenarios.h): a real-scale
// spatial phase with a 16 m lift within 9 m of the start. The mu-based cold start stalls
// (Hessian regularization 1e6 to 1e12 from about iteration 100, 1-5 s an iteration) and ran
// into the study's 120 s time limit; the constant start converges in about 200 iterations.
class StalledColdStart : public ::testing::Test {
 protected:
  static Scenario SteepLiftNextToTheStart() {
    Scenario scenario;
    std::string error;
    EXPECT_TRUE(LoadScenario(std::string(STSOPT_SOURCE_DIR) +
                                 "/tests/data/spatial-real-steep-lift-stalls-cold.json",
                             &scenario, &error))
        << error;
    return scenario;
  }
  StalledColdStart()
      : frame_(SteepLiftNextToTheStart()),
        problem_(frame_.scenario()),
        scaled_(problem_, problem_.scaling()) {}

  const transcription::SolverFrame frame_;
  const transcription::CollocationProblem problem_;
  const nlp::ScaledProblem scaled_;
};

TEST_F(StalledColdStart, IsStoppedAndRetriedWithConstantBoundMultipliers) {
  solver::IpoptSettings settings;
  // Before the stall rule this solve ran into the deadline (kTimeLimit) instead.
  settings.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(150);
  settings.time_limit = 150;
  solver::IpoptSettings first_settings = settings;
  first_settings.stall_iterations = solver::kColdStartStallIterations;
  const solver::IpoptResult first = solver::RunIpopt(scaled_, first_settings, nullptr);
  ASSERT_TRUE(first.stalled) << first.status_name << ": " << first.message;
  EXPECT_NE(first.status, SolveStatus::kConverged);

  const solver::IpoptResult result = solver::SolveWithIpopt(scaled_, settings, nullptr);
  ASSERT_EQ(result.status, SolveStatus::kConverged) << result.message;
  EXPECT_NE(result.message.find("retried cold (bound_mult_init_method constant) after a stalled "
                                "start (Hessian regularization >= 1e+06 in 5 iterations)"),
            std::string::npos)
      << result.message;
  EXPECT_GT(result.iterations, first.iterations);
}

// The stall rule must not touch a healthy start: the paper's cold start never regularizes by
// 1e6, so with the rule on it is the same run, iteration for iteration.
TEST(ColdStartStallRule, LeavesTheHealthyPaperStartAlone) {
  const transcription::CollocationProblem problem(PaperScenario(kSpatialPhases));
  const nlp::ScaledProblem scaled(problem, problem.scaling());
  solver::IpoptSettings watched;
  watched.stall_iterations = solver::kColdStartStallIterations;
  const solver::IpoptResult with_rule = solver::RunIpopt(scaled, watched, nullptr);
  EXPECT_FALSE(with_rule.stalled);
  ASSERT_EQ(with_rule.status, SolveStatus::kConverged) << with_rule.message;
  EXPECT_EQ(with_rule.iterations, solver::RunIpopt(scaled, {}, nullptr).iterations);
}

}  // namespace
}  // namespace stsopt
