// Direct Legendre collocation of the crane problem as an NLP: the phases of phase_plan.h (the
// paper's spatial phase, section 3, alone, or between two time phases), the rows of the
// families in row_family.h at the points of each phase's stages, the state and force bounds,
// the rest points, the junctions between phases and the Mayer objective; and the pieces that
// span the whole move (move_piece.h): the peak grid power and the DC-bus store.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "nlp/problem.h"
#include "nlp/scaled_problem.h"
#include "stsopt/scenario.h"
#include "transcription/characteristic_scales.h"
#include "transcription/grid_obstacles.h"
#include "transcription/move_piece.h"
#include "transcription/peak_power_piece.h"
#include "transcription/phase_plan.h"
#include "transcription/row_family.h"
#include "transcription/spatial_stages.h"
#include "transcription/storage_piece.h"
#include "transcription/term_assembly.h"
#include "transcription/time_stages.h"
#include "transcription/variable_layout.h"

namespace stsopt::transcription {

class CollocationProblem final : public nlp::Problem {
 public:
  explicit CollocationProblem(const Scenario& scenario);
  ~CollocationProblem() override;
  CollocationProblem(const CollocationProblem&) = delete;  // its row families point into it
  CollocationProblem& operator=(const CollocationProblem&) = delete;

  int num_variables() const override { return num_variables_; }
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
  // Stage N holds the end node alone and no rows. With time phases the phases' stages follow
  // in time order (a time phase's durations too): a time phase's end node belongs to the next
  // phase's first stage, with the rows joining the two; the spatial end node is a stage of its
  // own, with the rows joining it to phase C; the last phase's end node is the last stage.
  nlp::StageStructure Stages() const override { return stage_structure_; }

  // The size of every variable and row in the scenario's own units, for nlp::ScaledProblem
  // (see characteristic_scales.h), and the objective's size at the initial guess.
  const nlp::Scaling& scaling() const { return scaling_; }

  const Scenario& scenario() const { return scenario_; }
  // The spatial phase (the only one with "phases": "spatial").
  const SpatialStages& stages() const { return stages_; }
  // The time phases A (lift-off) and C (set-down), null with "phases": "spatial"; the vertical
  // lift before A and lowering after C, null without start.lift / end.lower.
  bool timed_ends() const { return lift_off_ != nullptr; }
  const TimeStages* lift_off() const { return lift_off_.get(); }
  const TimeStages* set_down() const { return set_down_.get(); }
  const TimeStages* hoist_lift() const { return hoist_lift_.get(); }
  const TimeStages* hoist_lower() const { return hoist_lower_.get(); }
  // [m/s] the least dx_p across a junction (phase_plan.h); 0 without time phases.
  double min_junction_speed() const { return min_junction_speed_; }

  // The move's intervals in the order of time over all phases: the lift's, A's, the spatial
  // ones, C's, the lowering's. The numbers are trajectory.csv's phase column.
  enum Phase { kLiftOff = 0, kSpatialPhase = 1, kSetDown = 2, kHoistLift = 3, kHoistLower = 4 };
  // The phases there are, in time order.
  std::vector<Phase> PhasesInOrder() const;
  // The time phase `phase`, null for the spatial phase (or a phase the move does not have).
  const TimeStages* TimePhase(Phase phase) const;
  struct PhaseInterval {
    Phase phase;
    int interval;  // within the phase
  };
  int num_move_intervals() const;
  PhaseInterval PhaseIntervalOf(int move_interval) const;
  // The move interval that is `phase`'s interval 0.
  int FirstMoveInterval(Phase phase) const;
  // At unit coordinate tau of a move interval: the state in the time phases' order (the
  // spatial states, x_p last: kNumTimePhaseStates), the inputs, z, and dt/dtau.
  void MoveStateAt(const double* x, int move_interval, double tau, double* state) const;
  void MoveInputsOf(const double* x, int move_interval, double* inputs) const;
  void MoveAuxAt(const double* x, int move_interval, double tau, double* aux) const;
  double MoveTimeRate(const double* x, int move_interval, double tau) const;
  const VariableLayout& layout() const { return stages_.layout(); }
  const std::vector<double>& grid() const { return stages_.grid(); }
  // Why this grid cannot hold the scenario (empty when it can): a rest point that would cut a
  // stack (RestPointConflict), or an interpolated bound row no node values can meet.
  const std::string& grid_conflict() const { return grid_conflict_; }
  // Collocation points in unit coordinates.
  const std::vector<double>& collocation_points() const { return stages_.collocation_points(); }

  // The spatial phase's state polynomial, inputs and epigraph polynomial of `interval` at unit
  // coordinate tau.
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
  // [W] z_T + z_H + drives.auxiliary_power and the move pieces' terms (the store's c - d) at
  // unit coordinate tau of a move interval: what the grid power rows bound.
  double GridPowerAt(const double* x, int move_interval, double tau) const;
  // With objective.peak_weight > 0 the last variable is the peak grid power p
  // (peak_power_piece.h); -1 without.
  int peak_variable() const { return peak_ != nullptr ? peak_->variable() : -1; }
  // The DC-bus store's variables (storage_piece.h), before p; null without drives.storage.
  const StorageLayout* storage() const { return store_ != nullptr ? &store_->layout() : nullptr; }

 private:
  // Every phase's rows in time order, stage by stage (the spatial phase alone is one phase).
  void AddRowFamilies();
  void SetBounds();
  // Index of the move's final state `component` (model::SpatialState).
  int FinalState(int component) const;
  void SetObjective();
  void ComputeVariableScales();
  double ObjectiveScale() const;

  Scenario scenario_;
  PhasePlan plan_;
  std::unique_ptr<TimeStages> hoist_lift_, lift_off_;
  SpatialStages stages_;
  std::unique_ptr<TimeStages> set_down_, hoist_lower_;
  int num_variables_ = 0;
  // In the order of their variables, after the phases'; the row families point into them.
  std::vector<std::unique_ptr<MovePiece>> pieces_;
  const StoragePiece* store_ = nullptr;   // among pieces_, or null
  const PeakPowerPiece* peak_ = nullptr;  // among pieces_, or null
  double min_junction_speed_ = 0.0;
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
