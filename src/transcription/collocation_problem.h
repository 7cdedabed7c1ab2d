// Direct Legendre collocation of the spatial crane problem (paper section 3) as an NLP.
//
// Per interval k of [x_k, x_k+1] the state is the degree-d polynomial through the interval
// start and the d Gauss points. It is stored by its values at the nodes {0, tau_1 .. tau_d-1, 1}
// (unit coordinates): the same polynomial, but the end value is a variable shared with the
// next interval, so continuity needs no constraint (for d = 1 the collocation state is the
// mean of the two ends). The dynamics are collocated at all d Gauss points; F_T, F_H are
// constant per interval; z_T, z_H are polynomials of degree q per interval, stored by values.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/crane_model.h"
#include "nlp/problem.h"
#include "nlp/scaled_problem.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "transcription/characteristic_scales.h"
#include "transcription/grid_obstacles.h"
#include "transcription/lagrange_basis.h"
#include "transcription/point_function.h"

namespace stsopt::transcription {

// Where each unknown lives in the NLP vector. Ordered interval by interval, so that the
// KKT matrix is banded.
class VariableLayout {
 public:
  VariableLayout(int intervals, int degree, int aux_degree);
  int intervals() const { return intervals_; }
  int degree() const { return degree_; }
  int aux_size() const { return aux_degree_ + 1; }
  int num_nodes() const { return intervals_ * degree_ + 1; }
  int size() const { return size_; }
  // State node r (0..d) of interval k is global node k d + r.
  int node(int interval, int r) const { return interval * degree_ + r; }
  int state(int node, int component) const;
  int input(int interval, int which) const;
  int aux(int interval, int drive, int coefficient) const;

 private:
  int block_start(int interval) const { return model::kNumSpatialStates + interval * block_; }
  int intervals_, degree_, aux_degree_, block_, size_;
};

class CollocationProblem final : public nlp::Problem {
 public:
  explicit CollocationProblem(const Scenario& scenario);
  ~CollocationProblem() override;

  int num_variables() const override { return layout_.size(); }
  int num_constraints() const override { return static_cast<int>(row_lower_.size()); }
  void VariableBounds(double* lower, double* upper) const override;
  void ConstraintBounds(double* lower, double* upper) const override;
  void InitialPoint(double* x) const override;
  double Objective(const double* x) const override;
  void ObjectiveGradient(const double* x, double* gradient) const override;
  void Constraints(const double* x, double* g) const override;
  const nlp::SparsityPattern& JacobianPattern() const override { return jacobian_pattern_; }
  void JacobianValues(const double* x, double* values) const override;
  const nlp::SparsityPattern& HessianPattern() const override { return hessian_pattern_; }
  void HessianValues(const double* x, double objective_factor, const double* multipliers,
                     double* values) const override;

  // The size of every variable and row in the scenario's own units, for nlp::ScaledProblem
  // (see characteristic_scales.h), and the objective's size at the initial guess.
  const nlp::Scaling& scaling() const { return scaling_; }

  const VariableLayout& layout() const { return layout_; }
  const std::vector<double>& grid() const { return grid_; }
  // Why this grid cannot hold the scenario (empty when it can): a rest point that would cut a
  // stack (RestPointConflict), or an interpolated bound row no node values can meet.
  const std::string& grid_conflict() const { return grid_conflict_; }
  // Collocation points in unit coordinates.
  const std::vector<double>& collocation_points() const { return collocation_points_; }

  // The state polynomial, inputs and epigraph polynomial of `interval` at unit coordinate tau.
  void StateAt(const double* x, int interval, double tau, double* state) const;
  void StateSlopeAt(const double* x, int interval, double tau, double* ds_dx) const;
  void InputsOf(const double* x, int interval, double* inputs) const;
  void AuxAt(const double* x, int interval, double tau, double* aux) const;

  // Rows at every interval end and collocation point, in order of x_p.
  std::vector<TrajectoryPoint> Trajectory(const double* x) const;
  double FinalTime(const double* x) const;
  double FinalEnergy(const double* x, int drive) const;

 private:
  struct Term;  // one point function, wired to the NLP's variables and rows
  using LinearCombination = std::vector<std::pair<int, double>>;  // (variable, weight)

  void AddCollocationRows(int interval);
  void AddEpigraphRows(int interval, double tau);
  void AddInterpolatedBoundRows(int interval, double tau);
  void AddGridPowerRow(int interval, double tau);
  void AddTrolleySpeedRow(int interval, double tau);
  int AddRow(double lower, double upper, double scale);
  void AddLinear(int row, const LinearCombination& combination, double scale);
  LinearCombination StateCombination(int interval, double tau, int component) const;
  LinearCombination SlopeCombination(int interval, double tau, int component) const;
  LinearCombination AuxCombination(int interval, double tau, int drive) const;
  double NodePosition(int interval, int r) const;
  double NodeMaxDepth(int interval, int r) const;
  double InterpolatedMaxDepth(int interval, double tau) const;
  void StateBounds(double max_depth, int component, double* lower, double* upper) const;
  std::string RestPointConflict() const;
  void ComputeVariableBounds();
  void ComputeVariableScales();
  double ObjectiveScale() const;
  void BuildSparsity();

  Scenario scenario_;
  VariableLayout layout_;
  std::vector<double> grid_;
  GridObstacles obstacles_;
  std::string grid_conflict_;
  std::vector<double> collocation_points_;
  LagrangeBasis state_basis_;
  LagrangeBasis aux_basis_;

  std::unique_ptr<PointFunction> left_side_, right_side_, powers_, trolley_speed_;
  std::vector<Term> terms_;
  struct LinearEntry {
    int row, variable;
    double coefficient;
  };
  std::vector<LinearEntry> linear_;
  std::vector<double> variable_lower_, variable_upper_;
  std::vector<double> row_lower_, row_upper_;
  std::vector<double> objective_gradient_;
  CharacteristicScales units_;
  nlp::Scaling scaling_;

  nlp::SparsityPattern jacobian_pattern_, hessian_pattern_;
  std::vector<int> linear_slots_;  // Jacobian slot of each linear entry
};

}  // namespace stsopt::transcription
