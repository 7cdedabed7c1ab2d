// The backends (stsopt::Backend) against each other: one optimizer interface with IPOPT and
// stage-ipm behind it; the same optimum, a feasible trajectory and the same replay verdict on
// the paper (ipopt-ldl, ipopt-stage and stage-ipm against ipopt-mumps) and the same optimum on
// two real cranes (ipopt-stage), IPOPT's delta_c regularization on a rank-deficient Jacobian
// with ipopt-ldl and, on a staged chain against its closed form, with both; ipopt-stage
// through IPOPT's restoration phase; and --backend on the command line.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "duplicated_row_problem.h"
#include "ip_algorithm/ip_solver.h"
#include "linear_solver/ma27_api.h"
#include "nlp/problem.h"
#include "solver/ipopt_solver.h"
#include "solver/nlp_solver.h"
#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {
namespace {

Solution SolveWith(const Scenario& scenario, Backend backend) {
  SolveOptions options;
  options.backend = backend;
  return Solve(scenario, options);
}

// An nlp::Problem solved as Solve does, through the one optimizer interface.
nlp::SolverResult SolveNlp(const nlp::Problem& problem, Backend backend) {
  return solver::MakeNlpSolver(backend, {}, nullptr)->Solve(problem, {}, nullptr);
}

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
// the stage order (StageLdlt), and stage-ipm is our own interior point method: every backend
// must find the same optimum, a collocation-feasible trajectory and the same verdict of the
// replays as ipopt-mumps.
TEST(Backends, SameOptimumOnThePaperAtBothEndsAndTheMiddleOfTheFront) {
  for (double alpha : {0.01, 0.5, 0.99}) {
    Scenario scenario = PaperScenario(kSpatialPhases);
    scenario.alpha = alpha;
    SolveOptions mumps;
    mumps.backend = Backend::kIpoptMumps;
    const Solution reference = Solve(scenario, mumps);
    ASSERT_TRUE(reference.summary.converged()) << reference.summary.FullReport();
    const Verification reference_verification = Verify(reference);
    for (Backend backend : {Backend::kIpoptLdl, Backend::kIpoptStage, Backend::kStageIpm}) {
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
      // ipopt-stage's main system went through StageLdlt (and a restoration phase's would);
      // ipopt-ldl's never does, and stage-ipm factors its own systems, not through MA27's API.
      if (backend == Backend::kIpoptStage)
        EXPECT_GT(statistics.stage_factorizations, ours.summary.iterations / 2);
      else
        EXPECT_EQ(statistics.stage_factorizations, 0);
      // The status line names the optimizer that ran, and a stage-ipm report never IPOPT.
      const std::string report = ours.summary.FullReport();
      EXPECT_NE(report.find("(" + std::string(OptimizerName(backend)) + ": "), std::string::npos)
          << report;
      if (backend == Backend::kStageIpm) EXPECT_EQ(report.find("IPOPT"), std::string::npos);
      EXPECT_GT(ours.summary.iterations, 0);
      EXPECT_GT(ours.summary.kkt_time, 0);
      EXPECT_GT(ours.summary.evaluation_time, 0);
      EXPECT_LE(ours.summary.kkt_time, ours.summary.solver_time);
      const Verification verification = Verify(ours);
      EXPECT_LT(verification.max_collocation_defect, 1e-6);
      EXPECT_GT(verification.polynomial_clearance, -1e-6);
      EXPECT_EQ(verification.verified(), reference_verification.verified())
          << verification.reason << " / " << reference_verification.reason;
      EXPECT_NEAR(verification.drive.measures.clearance,
                  reference_verification.drive.measures.clearance, 1e-4);
    }
  }
}

// Beyond the paper, a few of the cases `make compare-backends` solves (bench/backend_comparison.py,
// docs/performance.md) where ipopt-stage finds MUMPS's optimum: a real crane as built in and a
// scenario file, cold. (The whole comparison is not clean yet, which is why it is not here.)
TEST(Backends, StageFindsMumpsOptimumOnRealCranes) {
  const struct {
    std::string scenario;
    double alpha;
  } cases[] = {{"post-panamax-discharge", 0.01},
               {STSOPT_SOURCE_DIR "/tests/data/real40t.json", 0.5}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.scenario + ", alpha " + std::to_string(c.alpha));
    Scenario scenario;
    std::string error;
    ASSERT_TRUE(LoadScenario(c.scenario, &scenario, &error)) << error;
    scenario.alpha = c.alpha;
    const Solution reference = SolveWith(scenario, Backend::kIpoptMumps);
    ASSERT_TRUE(reference.summary.converged()) << reference.summary.FullReport();
    const Solution ours = SolveWith(scenario, Backend::kIpoptStage);
    ASSERT_TRUE(ours.summary.converged()) << ours.summary.FullReport();
    EXPECT_NEAR(ours.summary.objective, reference.summary.objective,
                1e-6 * std::abs(reference.summary.objective));
  }
}

TEST(Backends, LdlReportsTheSingularJacobianAndIpoptRegularizesIt) {
  const DuplicatedRow problem;  // ipopt-ldl factors the whole matrix, its stages unused
  linear_solver::ResetMa27ThreadStatistics();
  const nlp::SolverResult result = SolveNlp(problem, Backend::kIpoptLdl);
  const linear_solver::Ma27Statistics statistics = linear_solver::Ma27ThreadStatistics();
  ASSERT_EQ(result.status, SolveStatus::kConverged) << result.status_name << " " << result.message;
  EXPECT_GT(statistics.singular_reports, 0);  // what makes IPOPT set delta_c
  EXPECT_NEAR(result.solution.x[0], 0.5, 1e-8);
  EXPECT_NEAR(result.solution.x[1], 0.5, 1e-8);
  EXPECT_NEAR(result.solution.x[2], 0.0, 1e-8);
}

// One interface, two optimizers: MakeNlpSolver gives each backend its own; stage-ipm refuses
// IPOPT's options. Through the interface a solve is the very one the optimizer makes when
// called itself (bit for bit), and the settings reach it: an iteration limit of 2 stops it
// there, its progress reports come through for every iterate, the start included, a
// deadline already past stops it at its start with the time limit in the message, and a looser
// tolerance ends it sooner.
// DuplicatedRow with x2 >= 1, so that the barrier takes a few iterations to the optimum
// (0.5, 0.5, 1).
class DuplicatedRowWithBound : public DuplicatedRow {
 public:
  void VariableBounds(double* lower, double* upper) const override {
    DuplicatedRow::VariableBounds(lower, upper);
    lower[2] = 1;
  }
};

TEST(Backends, EachIsOneOptimizerBehindTheSameInterface) {
  const DuplicatedRowWithBound problem;
  std::string error;
  for (Backend backend : AllBackends()) {
    SCOPED_TRACE(ToString(backend));
    const std::unique_ptr<solver::NlpSolver> optimizer = solver::MakeNlpSolver(backend, {}, &error);
    ASSERT_NE(optimizer, nullptr) << error;
    nlp::SolverResult direct;
    if (backend == Backend::kStageIpm) {
      direct = ip_algorithm::SolveWithStageIpm(problem, {}, nullptr);
    } else {
      solver::IpoptSettings ipopt;
      ipopt.backend = backend;
      direct = solver::SolveWithIpopt(problem, ipopt, nullptr);
    }
    const nlp::SolverResult ours = optimizer->Solve(problem, {}, nullptr);
    ASSERT_EQ(ours.status, SolveStatus::kConverged) << ours.status_name << " " << ours.message;
    EXPECT_EQ(ours.status_name, direct.status_name);
    EXPECT_EQ(ours.iterations, direct.iterations);
    EXPECT_EQ(ours.solution.x, direct.solution.x);
    EXPECT_EQ(ours.solution.constraint_multipliers, direct.solution.constraint_multipliers);
    EXPECT_NEAR(ours.solution.x[0], 0.5, 1e-8);
    EXPECT_NEAR(ours.solution.x[2], 1.0, 1e-7);
    ASSERT_GT(ours.iterations, 2);

    nlp::SolverSettings settings;
    settings.max_iterations = 2;
    std::vector<int> reported;
    settings.progress = [&reported](const SolveProgress& p) { reported.push_back(p.iteration); };
    const nlp::SolverResult limited = optimizer->Solve(problem, settings, nullptr);
    EXPECT_EQ(limited.status, SolveStatus::kIterationLimit) << limited.status_name;
    EXPECT_EQ(limited.iterations, 2);
    // Every iterate once, the start included, as the interface says (nlp/solver_types.h).
    EXPECT_EQ(reported, (std::vector<int>{0, 1, 2}));
    // The deadline and its time limit reach it too: one already past stops the solve at its
    // start as kTimeLimit, with the limit in the message. A looser tolerance (both of them)
    // stops it earlier than the default one.
    nlp::SolverSettings timed;
    timed.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    timed.time_limit = 7.25;
    const nlp::SolverResult stopped = optimizer->Solve(problem, timed, nullptr);
    EXPECT_EQ(stopped.status, SolveStatus::kTimeLimit) << stopped.status_name;
    EXPECT_EQ(stopped.iterations, 0);
    EXPECT_NE(stopped.message.find("7.25 s"), std::string::npos) << stopped.message;
    nlp::SolverSettings loose;
    loose.tolerance = 1e-2;
    loose.complementarity_tolerance = 1e-2;
    const nlp::SolverResult early = optimizer->Solve(problem, loose, nullptr);
    EXPECT_EQ(early.status, SolveStatus::kConverged) << early.status_name;
    EXPECT_LT(early.iterations, ours.iterations);
  }
  EXPECT_NE(solver::MakeNlpSolver(Backend::kIpoptLdl, {{"max_iter", "10"}}, &error), nullptr);
  error.clear();
  EXPECT_EQ(solver::MakeNlpSolver(Backend::kStageIpm, {{"max_iter", "10"}}, &error), nullptr);
  EXPECT_NE(error.find("ipopt_options"), std::string::npos) << error;
}

// A chain x_k+1 = x_k + u_k (k < n), x_0 = 1, min sum u_k^2 + x_n^2, each dynamics row given
// twice (once doubled): the Jacobian has rank n + 1 of 2 n + 1 rows, so every KKT matrix with
// delta_c = 0 is singular and IPOPT must regularize it (delta_c). It declares its stages (stage k:
// x_k, u_k and its rows; the last x_n alone), so ipopt-stage factors it with StageLdlt. The
// optimum in closed form: every u_k = -1 / (n + 1), x_k = 1 - k / (n + 1).
class ChainWithDuplicatedDynamics : public nlp::Problem {
 public:
  static constexpr int kStages = 6;
  ChainWithDuplicatedDynamics() {
    // Row 0: x_0 = 1; rows 2k+1, 2k+2: (1, 2) x (x_k+1 - x_k - u_k) = 0.
    AddEntry(0, X(0));
    for (int k = 0; k < kStages; ++k)
      for (int copy = 1; copy <= 2; ++copy) {
        AddEntry(2 * k + copy, X(k));
        AddEntry(2 * k + copy, U(k));
        AddEntry(2 * k + copy, X(k + 1));
      }
    for (int k = 0; k < kStages; ++k) hessian_.rows.push_back(U(k)), hessian_.cols.push_back(U(k));
    hessian_.rows.push_back(X(kStages));
    hessian_.cols.push_back(X(kStages));
  }
  static int X(int k) { return 2 * k; }
  static int U(int k) { return 2 * k + 1; }
  int num_variables() const override { return 2 * kStages + 1; }
  int num_constraints() const override { return 2 * kStages + 1; }
  void VariableBounds(double* lower, double* upper) const override {
    for (int i = 0; i < num_variables(); ++i) lower[i] = -INFINITY, upper[i] = INFINITY;
  }
  void ConstraintBounds(double* lower, double* upper) const override {
    for (int i = 0; i < num_constraints(); ++i) lower[i] = upper[i] = 0;
    lower[0] = upper[0] = 1;
  }
  void InitialPoint(double* x) const override {
    for (int i = 0; i < num_variables(); ++i) x[i] = 0.3 * (i % 3) - 0.2;
  }
  double Objective(const double* x) const override {
    double f = x[X(kStages)] * x[X(kStages)];
    for (int k = 0; k < kStages; ++k) f += x[U(k)] * x[U(k)];
    return f;
  }
  void ObjectiveGradient(const double* x, double* g) const override {
    for (int i = 0; i < num_variables(); ++i) g[i] = 0;
    for (int k = 0; k < kStages; ++k) g[U(k)] = 2 * x[U(k)];
    g[X(kStages)] = 2 * x[X(kStages)];
  }
  void Constraints(const double* x, double* g) const override {
    g[0] = x[X(0)];
    for (int k = 0; k < kStages; ++k)
      for (int copy = 1; copy <= 2; ++copy)
        g[2 * k + copy] = copy * (x[X(k + 1)] - x[X(k)] - x[U(k)]);
  }
  const nlp::SparsityPattern& JacobianPattern() const override { return jacobian_; }
  void JacobianValues(const double*, double* v) const override {
    int i = 0;
    v[i++] = 1;
    for (int k = 0; k < kStages; ++k)
      for (int copy = 1; copy <= 2; ++copy) v[i++] = -copy, v[i++] = -copy, v[i++] = copy;
  }
  const nlp::SparsityPattern& HessianPattern() const override { return hessian_; }
  void HessianValues(const double*, double factor, const double*, double* v) const override {
    for (int i = 0; i <= kStages; ++i) v[i] = 2 * factor;
  }
  // Stage k < n: x_k, u_k and the rows of x_k+1 (stage 0 also x_0 = 1); stage n: x_n alone.
  nlp::StageStructure Stages() const override {
    nlp::StageStructure stages;
    for (int k = 0; k <= kStages; ++k) {
      stages.variable_begin.push_back(X(k));
      stages.row_begin.push_back(k == 0 ? 0 : 2 * k + 1);
    }
    stages.variable_begin.push_back(num_variables());
    stages.row_begin.push_back(num_constraints());
    return stages;
  }

 private:
  void AddEntry(int row, int col) { jacobian_.rows.push_back(row), jacobian_.cols.push_back(col); }
  nlp::SparsityPattern jacobian_, hessian_;
};

TEST(Backends, BothOfOursReportASingularStagedJacobianAndIpoptRegularizesIt) {
  const ChainWithDuplicatedDynamics problem;
  const int n = ChainWithDuplicatedDynamics::kStages;
  for (Backend backend : {Backend::kIpoptLdl, Backend::kIpoptStage}) {
    SCOPED_TRACE(ToString(backend));
    linear_solver::ResetMa27ThreadStatistics();
    const nlp::SolverResult result = SolveNlp(problem, backend);
    const linear_solver::Ma27Statistics statistics = linear_solver::Ma27ThreadStatistics();
    ASSERT_EQ(result.status, SolveStatus::kConverged)
        << result.status_name << " " << result.message;
    EXPECT_GT(statistics.singular_reports, 0);  // what makes IPOPT set delta_c
    if (backend == Backend::kIpoptStage)
      EXPECT_EQ(statistics.stage_factorizations, statistics.factorizations);
    else
      EXPECT_EQ(statistics.stage_factorizations, 0);
    using Chain = ChainWithDuplicatedDynamics;
    for (int k = 0; k <= n; ++k) {
      EXPECT_NEAR(result.solution.x[Chain::X(k)], 1.0 - k / (n + 1.0), 1e-7) << "x_" << k;
      if (k < n) EXPECT_NEAR(result.solution.x[Chain::U(k)], -1.0 / (n + 1.0), 1e-7) << "u_" << k;
    }
  }
}

// IPOPT 3.11's restoration phase reduces its augmented system to one of the main system's size
// and layout (its AugRestoSystemSolver) before it reaches the linear solver, so with ipopt-stage
// StageLdlt factors it too: start_with_resto makes IPOPT begin there (iterations 1r and 2r with
// print_level 5), and the optimum must still be MUMPS's.
TEST(Backends, StageFactorsTheRestorationPhaseAndFindsTheSameOptimum) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.alpha = 0.5;
  const Solution reference = SolveWith(scenario, Backend::kIpoptMumps);
  ASSERT_TRUE(reference.summary.converged()) << reference.summary.FullReport();
  SolveOptions options;
  options.backend = Backend::kIpoptStage;
  options.ipopt_options["start_with_resto"] = "yes";
  linear_solver::ResetMa27ThreadStatistics();
  const Solution ours = Solve(scenario, options);
  const linear_solver::Ma27Statistics statistics = linear_solver::Ma27ThreadStatistics();
  ASSERT_TRUE(ours.summary.converged()) << ours.summary.FullReport();
  EXPECT_GT(statistics.stage_factorizations, ours.summary.iterations / 2);
  EXPECT_EQ(statistics.factorizations, statistics.stage_factorizations);
  EXPECT_NEAR(ours.summary.objective, reference.summary.objective,
              1e-6 * std::abs(reference.summary.objective));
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
