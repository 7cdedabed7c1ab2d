// The backends (stsopt::Backend) against each other: the same optimum on the paper (ipopt-ldl
// and ipopt-stage against ipopt-mumps), IPOPT's delta_c regularization on a rank-deficient
// Jacobian with ipopt-ldl, and --backend on the command line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "linear_solver/ma27_api.h"
#include "nlp/problem.h"
#include "solver/ipopt_solver.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt {
namespace {

TEST(Backends, NamesReadBack) {
  for (Backend backend : AllBackends()) {
    Backend read = backend == Backend::kIpoptMumps ? Backend::kIpoptLdl : Backend::kIpoptMumps;
    ASSERT_TRUE(BackendFromString(ToString(backend), &read));
    EXPECT_EQ(read, backend);
  }
  Backend unchanged = Backend::kIpoptLdl;
  EXPECT_FALSE(BackendFromString("ma57", &unchanged));
}

// The ends of the front are where the 1x1 factorization alone got the inertia wrong near the
// optimum and IPOPT stopped at its acceptable level; with the threshold-pivoting fallback
// ipopt-ldl meets tol there too (README, Backends). ipopt-stage factors IPOPT's main system in
// the stage order (StageLdlt) and must find the same optimum.
TEST(Backends, SameOptimumOnThePaperAtBothEndsAndTheMiddleOfTheFront) {
  for (double alpha : {0.01, 0.5, 0.99}) {
    Scenario scenario = PaperScenario(kSpatialPhases);
    scenario.alpha = alpha;
    SolveOptions mumps;
    mumps.backend = Backend::kIpoptMumps;
    const Solution reference = Solve(scenario, mumps);
    ASSERT_TRUE(reference.summary.converged()) << reference.summary.FullReport();
    for (Backend backend : {Backend::kIpoptLdl, Backend::kIpoptStage}) {
      SCOPED_TRACE(std::string(ToString(backend)) + ", alpha " + std::to_string(alpha));
      SolveOptions options;
      options.backend = backend;
      linear_solver::ResetMa27ThreadStatistics();
      const Solution ours = Solve(scenario, options);
      const linear_solver::Ma27Statistics statistics = linear_solver::Ma27ThreadStatistics();
      ASSERT_TRUE(ours.summary.converged()) << ours.summary.FullReport();
      EXPECT_EQ(ours.summary.backend, backend);
      EXPECT_NEAR(ours.summary.objective, reference.summary.objective,
                  1e-6 * std::abs(reference.summary.objective));
      EXPECT_NEAR(ours.final_time, reference.final_time, 1e-5 * reference.final_time);
      // ipopt-stage's main system went through StageLdlt (the restoration phase need not).
      if (backend == Backend::kIpoptStage)
        EXPECT_GT(statistics.stage_factorizations, ours.summary.iterations / 2);
      else
        EXPECT_EQ(statistics.stage_factorizations, 0);
    }
  }
}

// min x0^2 + x1^2 + x2^2  s.t.  x0 + x1 = 1,  2 x0 + 2 x1 = 2,  x2 free: the two constraints
// are one, so the KKT matrix is singular for delta_c = 0 and IPOPT must regularize it.
class DuplicatedConstraint : public nlp::Problem {
 public:
  DuplicatedConstraint() {
    jacobian_.rows = {0, 0, 1, 1};
    jacobian_.cols = {0, 1, 0, 1};
    hessian_.rows = {0, 1, 2};
    hessian_.cols = {0, 1, 2};
  }
  int num_variables() const override { return 3; }
  int num_constraints() const override { return 2; }
  void VariableBounds(double* lower, double* upper) const override {
    for (int i = 0; i < 3; ++i) lower[i] = -INFINITY, upper[i] = INFINITY;
  }
  void ConstraintBounds(double* lower, double* upper) const override {
    lower[0] = upper[0] = 1;
    lower[1] = upper[1] = 2;
  }
  void InitialPoint(double* x) const override { x[0] = 3, x[1] = -1, x[2] = 1; }
  double Objective(const double* x) const override {
    return x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
  }
  void ObjectiveGradient(const double* x, double* g) const override {
    for (int i = 0; i < 3; ++i) g[i] = 2 * x[i];
  }
  void Constraints(const double* x, double* g) const override {
    g[0] = x[0] + x[1];
    g[1] = 2 * x[0] + 2 * x[1];
  }
  const nlp::SparsityPattern& JacobianPattern() const override { return jacobian_; }
  void JacobianValues(const double*, double* v) const override { v[0] = v[1] = 1, v[2] = v[3] = 2; }
  const nlp::SparsityPattern& HessianPattern() const override { return hessian_; }
  void HessianValues(const double*, double factor, const double*, double* v) const override {
    v[0] = v[1] = v[2] = 2 * factor;
  }

 private:
  nlp::SparsityPattern jacobian_, hessian_;
};

TEST(Backends, LdlReportsTheSingularJacobianAndIpoptRegularizesIt) {
  const DuplicatedConstraint problem;
  solver::IpoptSettings settings;
  settings.backend = Backend::kIpoptLdl;
  linear_solver::ResetMa27ThreadStatistics();
  const solver::IpoptResult result = solver::SolveWithIpopt(problem, settings, nullptr);
  const linear_solver::Ma27Statistics statistics = linear_solver::Ma27ThreadStatistics();
  ASSERT_EQ(result.status, SolveStatus::kConverged) << result.status_name << " " << result.message;
  EXPECT_GT(statistics.singular_reports, 0);  // what makes IPOPT set delta_c
  EXPECT_NEAR(result.solution.x[0], 0.5, 1e-8);
  EXPECT_NEAR(result.solution.x[1], 0.5, 1e-8);
  EXPECT_NEAR(result.solution.x[2], 0.0, 1e-8);
}

// A path under a folder of this run's own: a fixed name in /tmp would be shared by every build
// tree on the machine, and two suites running at once would trip over each other's outputs.
std::string FreshPath(const std::string& name) {
  char pattern[] = "/tmp/stsopt_test_backends.XXXXXX";
  if (mkdtemp(pattern) == nullptr) return ::testing::TempDir() + name;
  return std::string(pattern) + "/" + name;
}

int ExitCode(const std::string& line) {
  const int status = std::system((std::string(STSOPT_CLI) + " " + line + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Backends, EveryCommandThatSolvesTakesTheBackendOption) {
  // A regular file as the output's parent: the folder check fails (exit 5) right after the
  // options are taken, so a known backend gets that far and an unknown one stops at exit 2.
  const std::string file = FreshPath("backend_not_a_folder");
  std::FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
  for (const std::string command : {"solve paper", "pareto paper", "convergence paper"}) {
    EXPECT_EQ(ExitCode(command + " --backend ma57 --out " + file + "/x"), 2) << command;
    EXPECT_EQ(ExitCode(command + " --backend ipopt-ldl --out " + file + "/x"), 5) << command;
    EXPECT_EQ(ExitCode(command + " --backend ipopt-mumps --out " + file + "/x"), 5) << command;
  }
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::path(file).parent_path(), ignored);
}

TEST(Backends, SolveCommandRunsWithIpoptLdl) {
  const std::string out = FreshPath("backend_ldl");
  const std::string line = std::string(STSOPT_CLI) + " solve paper --backend ipopt-ldl " +
                           "--no-verify --quiet --out " + out;
  const int status = std::system(line.c_str());
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::path(out).parent_path(), ignored);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace stsopt
