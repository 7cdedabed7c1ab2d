// Our own interior point method (src/ip_algorithm/, Backend::kStageIpm): exact on a small QP
// whose optimum and multipliers are known in closed form, warm starts, and a failure reported
// as one. Its optimum on the paper against ipopt-mumps's is test_backends.cpp's, with the
// other backends'.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "duplicated_row_problem.h"
#include "ip_algorithm/ip_solver.h"
#include "nlp/problem.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt {
namespace {

// min sum_i (x_i - a_i)^2 over three stages of two variables, a = (2, -3, 0, 0, 0, 0), with
//   0 <= x0 <= 1 (x0 = 1, its upper bound active, z_U = 2),
//   -1 <= x1 <= 1 (x1 = -1, its lower bound active, z_L = 4),
//   x2 = 0.3 fixed by its bounds,
//   row 0 (stage 1): x3 + x4 = 1 (x3 = x4 = 0.5, y0 = -1),
//   row 1 (stage 2): x5 >= 2 (x5 = 2, y1 = -4; in f + y^T g a lower bound's y is negative).
// f* = 1 + 4 + 0.09 + 0.25 + 0.25 + 4 = 9.59.
class StagedQp : public nlp::Problem {
 public:
  explicit StagedQp(bool infeasible = false) : infeasible_(infeasible) {
    jacobian_.rows = {0, 0, 1};
    jacobian_.cols = {3, 4, 5};
    for (int i = 0; i < 6; ++i) hessian_.rows.push_back(i), hessian_.cols.push_back(i);
  }
  int num_variables() const override { return 6; }
  int num_constraints() const override { return 2; }
  void VariableBounds(double* lower, double* upper) const override {
    const double l[6] = {0, -1, 0.3, -INFINITY, -INFINITY, -INFINITY};
    const double u[6] = {1, 1, 0.3, INFINITY, INFINITY, INFINITY};
    for (int i = 0; i < 6; ++i) lower[i] = l[i], upper[i] = u[i];
    // Infeasible: x3, x4 in [0, 0.1] cannot sum to 1.
    if (infeasible_) lower[3] = lower[4] = 0, upper[3] = upper[4] = 0.1;
  }
  void ConstraintBounds(double* lower, double* upper) const override {
    lower[0] = upper[0] = 1;
    lower[1] = 2, upper[1] = INFINITY;
  }
  void InitialPoint(double* x) const override {
    for (int i = 0; i < 6; ++i) x[i] = 0.05;
  }
  double Objective(const double* x) const override {
    double f = 0;
    for (int i = 0; i < 6; ++i) f += (x[i] - kTarget[i]) * (x[i] - kTarget[i]);
    return f;
  }
  void ObjectiveGradient(const double* x, double* gradient) const override {
    for (int i = 0; i < 6; ++i) gradient[i] = 2 * (x[i] - kTarget[i]);
  }
  void Constraints(const double* x, double* g) const override {
    g[0] = x[3] + x[4];
    g[1] = x[5];
  }
  const nlp::SparsityPattern& JacobianPattern() const override { return jacobian_; }
  void JacobianValues(const double*, double* values) const override {
    values[0] = values[1] = values[2] = 1;
  }
  const nlp::SparsityPattern& HessianPattern() const override { return hessian_; }
  void HessianValues(const double*, double objective_factor, const double*,
                     double* values) const override {
    for (int i = 0; i < 6; ++i) values[i] = 2 * objective_factor;
  }
  nlp::StageStructure Stages() const override { return {{0, 2, 4, 6}, {0, 0, 1, 2}}; }

 private:
  static constexpr double kTarget[6] = {2, -3, 0, 0, 0, 0};
  bool infeasible_;
  nlp::SparsityPattern jacobian_, hessian_;
};

TEST(StageIpm, SolvesABoundConstrainedQpExactly) {
  const StagedQp problem;
  ip_algorithm::IpSettings settings;
  const ip_algorithm::IpResult result = ip_algorithm::SolveWithStageIpm(problem, settings, nullptr);
  ASSERT_EQ(result.status, SolveStatus::kConverged) << result.message;
  const std::vector<double>& x = result.solution.x;
  // The bounds are relaxed by 1e-8 of max(1, |bound|) (IPOPT's bound_relax_factor; a fixed
  // variable's are not), so the active ones sit that far out, and f lies 2e-8 + 4e-8 + 8e-8
  // below 9.59.
  const double expected[6] = {1 + 1e-8, -1 - 1e-8, 0.3, 0.5, 0.5, 2 - 2e-8};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(x[i], expected[i], 1e-10) << "x" << i;
  EXPECT_NEAR(result.objective, 9.59 - 1.4e-7, 1e-9);
  EXPECT_NEAR(result.solution.bound_multipliers_upper[0], 2, 1e-6);
  EXPECT_NEAR(result.solution.bound_multipliers_lower[1], 4, 1e-6);
  EXPECT_NEAR(result.solution.bound_multipliers_lower[0], 0, 1e-6);
  EXPECT_NEAR(result.solution.constraint_multipliers[0], -1, 1e-6);
  EXPECT_NEAR(result.solution.constraint_multipliers[1], -4, 1e-6);
  // The fixed variable's multiplier from the Lagrangian's gradient: 2 (0.3 - 0) pushes down.
  EXPECT_NEAR(result.solution.bound_multipliers_lower[2], 0.6, 1e-6);
  EXPECT_GT(result.iterations, 0);
  EXPECT_GE(result.factorizations, result.iterations);
}

TEST(StageIpm, ReportsAnInfeasibleProblemAsAFailure) {
  const StagedQp problem(/*infeasible=*/true);
  ip_algorithm::IpSettings settings;
  settings.max_iterations = 300;
  const ip_algorithm::IpResult result = ip_algorithm::SolveWithStageIpm(problem, settings, nullptr);
  // Its least infeasibility is 0.8 (x3 + x4 <= 0.2): the line search finds no acceptable
  // step, and without a restoration phase that is where the method stops.
  EXPECT_EQ(result.status, SolveStatus::kFailed);
  EXPECT_EQ(result.status_name, "Restoration_Needed");
  EXPECT_NE(result.message.find("no restoration phase"), std::string::npos) << result.message;
}

// Without a stage structure the augmented system has no stage order: refused, not guessed.
class Unstaged : public StagedQp {
 public:
  nlp::StageStructure Stages() const override { return {}; }
};

TEST(StageIpm, RefusesAProblemWithoutStages) {
  const Unstaged problem;
  const ip_algorithm::IpResult result =
      ip_algorithm::SolveWithStageIpm(problem, ip_algorithm::IpSettings{}, nullptr);
  EXPECT_EQ(result.status, SolveStatus::kFailed);
  EXPECT_NE(result.message.find("stage structure"), std::string::npos) << result.message;
}

TEST(StageIpm, RefusesIpoptOptions) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  SolveOptions options;
  options.backend = Backend::kStageIpm;
  options.ipopt_options["max_iter"] = "10";
  const Solution solution = Solve(scenario, options);
  EXPECT_EQ(solution.summary.status, SolveStatus::kInvalidInput);
  EXPECT_NE(solution.summary.message.find("ipopt_options"), std::string::npos);
}

// DuplicatedRow (duplicated_row_problem.h): two equal rows, so the KKT matrix is singular for
// delta_c = 0 and the inertia correction must regularize it.
TEST(StageIpm, RegularizesASingularJacobian) {
  const DuplicatedRow problem;
  const ip_algorithm::IpResult result =
      ip_algorithm::SolveWithStageIpm(problem, ip_algorithm::IpSettings{}, nullptr);
  ASSERT_EQ(result.status, SolveStatus::kConverged) << result.message;
  EXPECT_GT(result.singular_iterations, 0);  // delta_c was needed
  EXPECT_NEAR(result.solution.x[0], 0.5, 1e-8);
  EXPECT_NEAR(result.solution.x[1], 0.5, 1e-8);
  EXPECT_NEAR(result.solution.x[2], 0.0, 1e-8);
  // Only y0 + 2 y1 = -1 is determined.
  EXPECT_NEAR(result.solution.constraint_multipliers[0] + 2 * result.solution.constraint_multipliers[1],
              -1, 1e-6);
}

// From its own optimum, primal and dual, the method stays there: a few iterations, the same
// objective. Some multipliers without the others are refused, not half used.
TEST(StageIpm, WarmStartsFromAPrimalDualPoint) {
  const StagedQp problem;
  const ip_algorithm::IpResult cold =
      ip_algorithm::SolveWithStageIpm(problem, ip_algorithm::IpSettings{}, nullptr);
  ASSERT_EQ(cold.status, SolveStatus::kConverged) << cold.message;
  const ip_algorithm::IpResult warm =
      ip_algorithm::SolveWithStageIpm(problem, ip_algorithm::IpSettings{}, &cold.solution);
  ASSERT_EQ(warm.status, SolveStatus::kConverged) << warm.message;
  EXPECT_NEAR(warm.objective, cold.objective, 1e-9);
  EXPECT_LT(warm.iterations, cold.iterations);

  NlpIterate partial = cold.solution;
  partial.constraint_multipliers.clear();
  const ip_algorithm::IpResult refused =
      ip_algorithm::SolveWithStageIpm(problem, ip_algorithm::IpSettings{}, &partial);
  EXPECT_EQ(refused.status, SolveStatus::kInvalidInput);
  EXPECT_NE(refused.message.find("multipliers"), std::string::npos) << refused.message;
}

TEST(StageIpm, WarmStartOnThePaperFromTheNeighbouringAlpha) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.alpha = 0.5;
  SolveOptions options;
  options.backend = Backend::kStageIpm;
  const Solution neighbour = Solve(scenario, options);
  ASSERT_TRUE(neighbour.summary.converged()) << neighbour.summary.FullReport();
  scenario.alpha = 0.51;
  const Solution cold = Solve(scenario, options);
  const Solution warm = Solve(scenario, options, &neighbour.iterate);
  ASSERT_TRUE(cold.summary.converged()) << cold.summary.FullReport();
  ASSERT_TRUE(warm.summary.converged()) << warm.summary.FullReport();
  EXPECT_NEAR(warm.summary.objective, cold.summary.objective,
              1e-6 * std::abs(cold.summary.objective));
  EXPECT_LT(warm.summary.iterations, cold.summary.iterations / 2);
}

}  // namespace
}  // namespace stsopt
