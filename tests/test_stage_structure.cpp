// The stage structure nlp::Problem declares for a stage-wise KKT solve (issue 10): the
// transcription declares it from its variable layout, and here it is held against the actual
// sparsity. Every Jacobian nonzero of a stage-k row and every Hessian nonzero must lie in stage
// k's own block or in the coupling block of k and k + 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "lossy_drives.h"
#include "nlp/scaled_problem.h"
#include "stsopt/scenario.h"
#include "transcription/collocation_problem.h"

namespace stsopt {
namespace {

// The stage whose range [begin[k], begin[k + 1]) holds `index`.
int StageOf(const std::vector<int>& begin, int index) {
  return static_cast<int>(std::upper_bound(begin.begin(), begin.end(), index) - begin.begin()) - 1;
}

void ExpectTrueStructure(const nlp::Problem& problem, int intervals, const std::string& name) {
  const nlp::StageStructure stages = problem.Stages();
  // One stage per interval and the end node's.
  ASSERT_EQ(stages.num_stages(), intervals + 1) << name;
  ASSERT_EQ(stages.row_begin.size(), stages.variable_begin.size()) << name;
  EXPECT_EQ(stages.variable_begin.front(), 0) << name;
  EXPECT_EQ(stages.variable_begin.back(), problem.num_variables()) << name;
  EXPECT_EQ(stages.row_begin.front(), 0) << name;
  EXPECT_EQ(stages.row_begin.back(), problem.num_constraints()) << name;
  for (int k = 0; k < stages.num_stages(); ++k) {
    EXPECT_LT(stages.variable_begin[k], stages.variable_begin[k + 1]) << name << " stage " << k;
    EXPECT_LE(stages.row_begin[k], stages.row_begin[k + 1]) << name << " stage " << k;
    if (k < intervals)
      EXPECT_LT(stages.row_begin[k], stages.row_begin[k + 1]) << name << " interval " << k;
  }

  // Each interval's rows reach into the next stage (its end node), and no further.
  std::vector<bool> couples(stages.num_stages(), false);
  const nlp::SparsityPattern& jacobian = problem.JacobianPattern();
  for (int e = 0; e < jacobian.size(); ++e) {
    const int row_stage = StageOf(stages.row_begin, jacobian.rows[e]);
    const int column_stage = StageOf(stages.variable_begin, jacobian.cols[e]);
    ASSERT_TRUE(column_stage == row_stage || column_stage == row_stage + 1)
        << name << ": Jacobian (" << jacobian.rows[e] << ", " << jacobian.cols[e]
        << ") of a stage-" << row_stage << " row on a stage-" << column_stage << " variable";
    if (column_stage == row_stage + 1) couples[row_stage] = true;
  }
  for (int k = 0; k < intervals; ++k) EXPECT_TRUE(couples[k]) << name << " interval " << k;

  const nlp::SparsityPattern& hessian = problem.HessianPattern();
  for (int e = 0; e < hessian.size(); ++e) {
    const int a = StageOf(stages.variable_begin, hessian.rows[e]);
    const int b = StageOf(stages.variable_begin, hessian.cols[e]);
    ASSERT_LE(std::abs(a - b), 1) << name << ": Hessian (" << hessian.rows[e] << ", "
                                  << hessian.cols[e] << ") joins stages " << a << " and " << b;
  }
}

TEST(StageStructure, HoldsForThePaperProblem) {
  const Scenario scenario = PaperScenario(kSpatialPhases);
  const transcription::CollocationProblem problem(scenario);
  ExpectTrueStructure(problem, scenario.discretization.intervals, "paper");
}

// Drive losses change the rows' functions, not which variables they touch; a peak variable
// (objective.peak_weight) joins every stage's grid power rows, so then there is none.
TEST(StageStructure, HoldsWithLossyDrivesAndIsNoneWithAPeakVariable) {
  Scenario scenario = WithLossyDrives(PaperScenario(kSpatialPhases), 0.9, 4e-3, {0.05, 0.1, 0.02}, 0.2, 0.05);
  scenario.limits.grid_power = 2.0;
  ExpectTrueStructure(transcription::CollocationProblem(scenario),
                      scenario.discretization.intervals, "lossy drives");
  scenario.objective.peak_weight = 0.1;
  const transcription::CollocationProblem with_peak(scenario);
  EXPECT_EQ(with_peak.peak_variable(), with_peak.num_variables() - 1);
  EXPECT_EQ(with_peak.Stages().num_stages(), 0);
}

TEST(StageStructure, HoldsOnAGradedDegreeTwoGridWithEveryDriveLimit) {
  // Every row family: degree 2 collocation, a quadratic z, and all the drive limits' rows.
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization = {30, 2, 2, kGradedGrid, 0.6, kSpatialPhases};
  scenario.limits.trolley_speed = 0.6;
  scenario.limits.hoist_speed = 0.5;
  scenario.limits.trolley_power = 0.5;
  scenario.limits.hoist_power = 2.0;
  scenario.limits.grid_power = 2.0;
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const transcription::CollocationProblem problem(scenario);
  ASSERT_EQ(problem.grid_conflict(), "");
  ExpectTrueStructure(problem, 30, "graded, degree 2");
}

// Time phases (issue 9): A's stages, then the spatial ones (the first also holding A's end node
// and the rows joining it), the spatial end node with the rows joining it to C, C's stages and
// C's end node. A's durations are kept equal by rows between neighbouring stages.
void ExpectTimedStructure(const Scenario& scenario, const std::string& name) {
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const transcription::CollocationProblem problem(scenario);
  ASSERT_TRUE(problem.timed_ends()) << name;
  ASSERT_EQ(problem.grid_conflict(), "") << name;
  const int time_intervals = scenario.discretization.time_intervals;
  const int spatial = problem.stages().intervals();
  ASSERT_EQ(problem.num_move_intervals(), 2 * time_intervals + spatial) << name;
  // The stages in the order of the phases: one more than the intervals for the spatial end.
  ExpectTrueStructure(problem, problem.num_move_intervals() + 1, name);
  const nlp::StageStructure stages = problem.Stages();
  EXPECT_EQ(stages.variable_begin[time_intervals], problem.lift_off()->layout().state(
                                                       time_intervals * problem.layout().degree(), 0))
      << name;
  EXPECT_EQ(stages.variable_begin[time_intervals + spatial + 1], problem.set_down()->layout().begin())
      << name;
  EXPECT_LT(problem.lift_off()->layout().end(), problem.set_down()->layout().begin()) << name;
}

TEST(StageStructure, HoldsForThePaperProblemWithTimedEnds) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.phases = kTimedEndsPhases;
  ExpectTimedStructure(scenario, "paper, timed ends");
}

TEST(StageStructure, HoldsWithTimedEndsOnAGradedDegreeTwoGridWithEveryDriveLimit) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization = {30, 2, 2, kGradedGrid, 0.6, kSpatialPhases};
  scenario.discretization.phases = kTimedEndsPhases;
  scenario.discretization.time_intervals = 5;
  scenario.limits.trolley_speed = 0.6;
  scenario.limits.hoist_speed = 0.5;
  scenario.limits.trolley_power = 0.5;
  scenario.limits.hoist_power = 2.0;
  scenario.limits.grid_power = 2.0;
  ExpectTimedStructure(scenario, "timed ends, graded, degree 2");
}

TEST(StageStructure, TheScaledProblemHasTheSameStages) {
  const transcription::CollocationProblem problem(PaperScenario(kSpatialPhases));
  const nlp::ScaledProblem scaled(problem, problem.scaling());
  EXPECT_EQ(scaled.Stages().variable_begin, problem.Stages().variable_begin);
  EXPECT_EQ(scaled.Stages().row_begin, problem.Stages().row_begin);
  ExpectTrueStructure(scaled, PaperScenario(kSpatialPhases).discretization.intervals, "scaled paper");
}

// A problem that declares nothing.
class Unstructured final : public nlp::Problem {
 public:
  int num_variables() const override { return 1; }
  int num_constraints() const override { return 0; }
  void VariableBounds(double*, double*) const override {}
  void ConstraintBounds(double*, double*) const override {}
  void InitialPoint(double* x) const override { x[0] = 0.0; }
  double Objective(const double* x) const override { return x[0] * x[0]; }
  void ObjectiveGradient(const double* x, double* gradient) const override { gradient[0] = 2 * x[0]; }
  void Constraints(const double*, double*) const override {}
  const nlp::SparsityPattern& JacobianPattern() const override { return jacobian_; }
  void JacobianValues(const double*, double*) const override {}
  const nlp::SparsityPattern& HessianPattern() const override { return hessian_; }
  void HessianValues(const double*, double factor, const double*, double* values) const override {
    values[0] = 2 * factor;
  }

 private:
  nlp::SparsityPattern jacobian_, hessian_{{0}, {0}};
};

TEST(StageStructure, AProblemThatDeclaresNoneHasNone) {
  const Unstructured problem;
  EXPECT_EQ(problem.Stages().num_stages(), 0);
  const nlp::Scaling scaling{{1.0}, {}, 1.0};
  EXPECT_EQ(nlp::ScaledProblem(problem, scaling).Stages().num_stages(), 0);
}

// The vertical phases (start.lift, end.lower) are two more time phases: the lift's stages come
// first, its end node opening A's first stage; C's end node opens the lowering's first stage.
TEST(StageStructure, HoldsWithALiftAndALowering) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.phases = kTimedEndsPhases;
  scenario.discretization.time_intervals = 4;
  scenario.limits.trolley_speed = 0.6;
  scenario.limits.trolley_power = 0.5;
  scenario.start.vertical_travel = 0.1;
  scenario.end.vertical_travel = 0.05;
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const transcription::CollocationProblem problem(scenario);
  ASSERT_NE(problem.hoist_lift(), nullptr);
  ASSERT_NE(problem.hoist_lower(), nullptr);
  const int spatial = problem.stages().intervals();
  ASSERT_EQ(problem.num_move_intervals(), 4 * 4 + spatial);
  ExpectTrueStructure(problem, problem.num_move_intervals() + 1, "lift and lowering");
  const nlp::StageStructure stages = problem.Stages();
  const transcription::VariableLayout& lift = problem.hoist_lift()->layout();
  EXPECT_EQ(lift.begin(), 0);
  EXPECT_EQ(stages.variable_begin[4], lift.state(lift.num_nodes() - 1, 0));
  EXPECT_EQ(problem.lift_off()->layout().begin(), lift.end());
  const transcription::VariableLayout& c = problem.set_down()->layout();
  EXPECT_EQ(problem.hoist_lower()->layout().begin(), c.end());
  EXPECT_EQ(stages.variable_begin[4 * 3 + spatial + 1], c.state(c.num_nodes() - 1, 0));
  EXPECT_EQ(problem.hoist_lower()->layout().end(), problem.num_variables());
}

}  // namespace
}  // namespace stsopt
