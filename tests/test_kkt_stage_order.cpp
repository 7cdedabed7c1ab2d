// IPOPT's augmented system in stage order (src/solver/kkt_stage_order.*), on the matrices IPOPT
// 3.11 itself hands its linear solver: a paper solve with ipopt-ldl, every MA27 call recorded
// on its way to our MA27 functions. The layout [x free, s, y_c, y_d] is checked in the matrix
// (each slack row holds its diagonal and a -1 to its inequality's multiplier, nothing else);
// the stage partition must pass StageLdlt's check that every entry couples neighbours only,
// and StageLdlt's inertia must be the one our MA27 functions (BlockLdlt / PivotingLdlt)
// returned to IPOPT, and Eigen's dense one on a few.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <HSLLoader.h>

#include <map>
#include <random>
#include <string>
#include <vector>

#include "linear_solver/ma27_api.h"
#include "linear_solver/stage_ldlt.h"
#include "linear_solver/symmetric_matrix.h"
#include "solver/kkt_stage_order.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"

namespace stsopt {
namespace {

struct Pattern {
  int dimension = 0;
  std::vector<int> rows, cols;
};
struct Factorization {
  int pattern = 0;
  std::vector<double> values;
  int info1 = 0, negative = 0;  // what our MA27 functions told IPOPT
};
struct Recording {
  std::vector<Pattern> patterns;
  std::map<int, int> pattern_of_handle;  // IKEEP[1] -> patterns
  std::vector<Factorization> factorizations;
};
Recording recording;

void RecordingMa27ad(int* N, int* NZ, const int* IRN, const int* ICN, int* IW, int* LIW,
                     int* IKEEP, int* IW1, int* NSTEPS, int* IFLAG, int* ICNTL, double* CNTL,
                     int* INFO, double* OPS) {
  stsopt_ma27ad(N, NZ, IRN, ICN, IW, LIW, IKEEP, IW1, NSTEPS, IFLAG, ICNTL, CNTL, INFO, OPS);
  recording.patterns.push_back({*N, std::vector<int>(IRN, IRN + *NZ),
                                std::vector<int>(ICN, ICN + *NZ)});
  recording.pattern_of_handle[IKEEP[1]] = static_cast<int>(recording.patterns.size()) - 1;
}
void RecordingMa27bd(int* N, int* NZ, const int* IRN, const int* ICN, double* A, int* LA,
                     int* IW, int* LIW, int* IKEEP, int* NSTEPS, int* MAXFRT, int* IW1,
                     int* ICNTL, double* CNTL, int* INFO) {
  Factorization f;
  f.pattern = recording.pattern_of_handle.at(IKEEP[1]);
  f.values.assign(A, A + *NZ);
  stsopt_ma27bd(N, NZ, IRN, ICN, A, LA, IW, LIW, IKEEP, NSTEPS, MAXFRT, IW1, ICNTL, CNTL, INFO);
  f.info1 = INFO[0];
  f.negative = INFO[14];
  recording.factorizations.push_back(std::move(f));
}

TEST(KktStageOrder, IpoptsMatricesOfThePaperFactorStageByStageWithTheirInertia) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 20;
  scenario.discretization.degree = 1;
  scenario.alpha = 0.5;
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  const std::optional<solver::KktStageOrder> order = solver::IpoptKktStageOrder(problem);
  ASSERT_TRUE(order.has_value());

  linear_solver::InstallMa27Api();  // ours first (once), then the recording wrappers
  LSL_setMA27(RecordingMa27ad, RecordingMa27bd, stsopt_ma27cd, stsopt_ma27id);
  SolveOptions options;
  options.backend = Backend::kIpoptLdl;
  const Solution solution = Solve(scenario, options);
  LSL_setMA27(stsopt_ma27ad, stsopt_ma27bd, stsopt_ma27cd, stsopt_ma27id);
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.message;

  const int nx = order->free_variables, nd = order->inequalities, nc = order->equalities;
  int main_system = -1;
  for (size_t p = 0; p < recording.patterns.size(); ++p)
    if (recording.patterns[p].dimension == order->dimension()) main_system = p;
  ASSERT_GE(main_system, 0) << "no MA27 matrix of the dimension " << order->dimension();
  ASSERT_GT(nd, 0);

  // The slack rows [nx, nx + nd): the diagonal and -1 at (nx + nd + nc + i, nx + i) only.
  const Pattern& pattern = recording.patterns[main_system];
  const Factorization* first = nullptr;
  for (const Factorization& f : recording.factorizations)
    if (f.pattern == main_system && first == nullptr) first = &f;
  ASSERT_NE(first, nullptr);
  std::vector<int> slack_entries(nd, 0);
  for (size_t t = 0; t < pattern.rows.size(); ++t) {
    const int i = pattern.rows[t] - 1, j = pattern.cols[t] - 1;
    for (int r : {i, j}) {
      if (r < nx || r >= nx + nd) continue;
      const int other = r == i ? j : i;
      if (other == r) continue;
      ++slack_entries[r - nx];
      EXPECT_EQ(other, nx + nd + nc + (r - nx)) << "slack row " << r;
      EXPECT_EQ(first->values[t], -1.0) << "slack row " << r;
    }
  }
  for (int i = 0; i < nd; ++i) EXPECT_EQ(slack_entries[i], 1) << "slack " << i;

  linear_solver::SymmetricMatrix matrix;
  int bad = 0;
  ASSERT_TRUE(matrix.SetPattern(pattern.dimension, pattern.rows.size(), pattern.rows.data(),
                                pattern.cols.data(), &bad));
  linear_solver::StageLdlt ldlt;
  std::string error;
  ASSERT_TRUE(ldlt.Analyse(matrix, order->partition, &error)) << error;

  int compared = 0, dense_checked = 0;
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  for (size_t k = 0; k < recording.factorizations.size(); ++k) {
    const Factorization& f = recording.factorizations[k];
    if (f.pattern != main_system || f.info1 != 0) continue;
    matrix.SetValues(f.values.data());
    const linear_solver::StageFactorResult result = ldlt.Factor(matrix, {});
    ASSERT_FALSE(result.factor.singular) << "factorization " << k;
    EXPECT_EQ(result.factor.negative_eigenvalues, f.negative) << "factorization " << k;
    EXPECT_EQ(result.factor.positive_eigenvalues + result.factor.negative_eigenvalues,
              pattern.dimension);
    std::vector<double> b(pattern.dimension), x;
    for (double& v : b) v = normal(random);
    x = b;
    EXPECT_LT(ldlt.Solve(matrix, x.data()).relative_residual, 1e-13) << "factorization " << k;
    ++compared;
    if (k % 25 == 0) {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(pattern.dimension, pattern.dimension);
      for (size_t t = 0; t < f.values.size(); ++t) {
        const int i = pattern.rows[t] - 1, j = pattern.cols[t] - 1;
        a(i, j) += f.values[t];
        if (i != j) a(j, i) += f.values[t];
      }
      const Eigen::VectorXd lambda =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a, Eigen::EigenvaluesOnly).eigenvalues();
      EXPECT_EQ(result.factor.negative_eigenvalues, (lambda.array() < 0).count())
          << "factorization " << k;
      ++dense_checked;
    }
  }
  EXPECT_GT(compared, 20);
  EXPECT_GT(dense_checked, 0);
}

}  // namespace
}  // namespace stsopt
