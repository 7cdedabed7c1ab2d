// The IPOPT backend's retry of a cold start it gave up on (solver/ipopt_cold_retry.cpp): on the
// paper with a 2 cm clearance the first cold run stops at a point of locally minimal
// infeasibility, and SolveWithIpopt then runs once more with constant bound multipliers and
// mumps_pivtol 1e-4, counting both runs. Each run is also made by hand here, with RunIpopt.
#include <gtest/gtest.h>

#include <string>

#include "nlp/scaled_problem.h"
#include "solver/ipopt_solver.h"
#include "stsopt/scenario.h"
#include "transcription/collocation_problem.h"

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

}  // namespace
}  // namespace stsopt
