// Direct Legendre collocation of the spatial crane problem (paper section 3) as an NLP: the
// stages of spatial_stages.h, the rows of the families in row_family.h at the points of each
// stage, the state and force bounds, the rest points and the Mayer objective.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "nlp/problem.h"
#include "nlp/scaled_problem.h"
#include "stsopt/scenario.h"
#include "transcription/characteristic_scales.h"
#include "transcription/grid_obstacles.h"
#include "transcription/row_family.h"
#include "transcription/spatial_stages.h"
#include "transcription/term_assembly.h"
#include "transcription/variable_layout.h"

namespace stsopt::transcription {

class CollocationProblem final : public nlp::Problem {
 public:
  explicit CollocationProblem(const Scenario& scenario);
  ~CollocationProblem() override;
  CollocationProblem(const CollocationProblem&) = delete;  // its row families point into it
  CollocationProblem& operator=(const CollocationProblem&) = delete;

  int num_variables() const override { return layout().size(); }
  int num_constraints() const override { return rows_.num_rows(); }
  void VariableBounds(double* lower, double* upper) const override;
  void ConstraintBounds(double* lower, double* upper) const override;
  // The initial guess (initial_guess.h) at the nodes, built once with the problem.
  void InitialPoint(double* x) const override;
  double Objective(const double* x) const override;
  void ObjectiveGradient(const double* x, double* gradient) const override;
  void Constraints(const double* x, double* g) const override;
  const nlp::SparsityPattern& JacobianPattern() const override { return rows_.jacobian_pattern(); }
  void JacobianValues(const double* x, double* values) const override;
  const nlp::SparsityPattern& HessianPattern() const override { return rows_.hessian_pattern(); }
  void HessianValues(const double* x, double objective_factor, const double* multipliers,
                     double* values) const override;
  // Stage k < N: the states of node k d (the interval's start), the interval's inputs, epigraph
  // coefficients and inner nodes, and the rows of interval k; its end node is stage k + 1's.
  // Stage N holds the end node alone and no rows.
  nlp::StageStructure Stages() const override { return stage_structure_; }

  // The size of every variable and row in the scenario's own units, for nlp::ScaledProblem
  // (see characteristic_scales.h), and the objective's size at the initial guess.
  const nlp::Scaling& scaling() const { return scaling_; }

  const Scenario& scenario() const { return scenario_; }
  const SpatialStages& stages() const { return stages_; }
  const VariableLayout& layout() const { return stages_.layout(); }
  const std::vector<double>& grid() const { return stages_.grid(); }
  // Why this grid cannot hold the scenario (empty when it can): a rest point that would cut a
  // stack (RestPointConflict), or an interpolated bound row no node values can meet.
  const std::string& grid_conflict() const { return grid_conflict_; }
  // Collocation points in unit coordinates.
  const std::vector<double>& collocation_points() const { return stages_.collocation_points(); }

  // The state polynomial, inputs and epigraph polynomial of `interval` at unit coordinate tau.
  void StateAt(const double* x, int interval, double tau, double* state) const {
    stages_.StateAt(x, interval, tau, state);
  }
  void StateSlopeAt(const double* x, int interval, double tau, double* ds_dx) const {
    stages_.StateSlopeAt(x, interval, tau, ds_dx);
  }
  void InputsOf(const double* x, int interval, double* inputs) const {
    stages_.InputsOf(x, interval, inputs);
  }
  void AuxAt(const double* x, int interval, double tau, double* aux) const {
    stages_.AuxAt(x, interval, tau, aux);
  }

  double FinalTime(const double* x) const;
  double FinalEnergy(const double* x, int drive) const;

 private:
  void AddRowFamilies();
  void SetObjective();
  void ComputeVariableScales();
  double ObjectiveScale() const;

  Scenario scenario_;
  SpatialStages stages_;
  GridObstacles obstacles_;
  std::string grid_conflict_;
  CharacteristicScales units_;
  std::vector<double> initial_point_;

  std::vector<std::unique_ptr<RowFamily>> families_;
  TermAssembly rows_;
  std::vector<double> variable_lower_, variable_upper_;
  std::vector<double> objective_gradient_;
  nlp::Scaling scaling_;
  nlp::StageStructure stage_structure_;
};

}  // namespace stsopt::transcription
