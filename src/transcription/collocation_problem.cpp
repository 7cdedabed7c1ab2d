#include "transcription/collocation_problem.h"

#include <algorithm>
#include <cmath>

#include "transcription/boundary_conditions.h"
#include "transcription/collocation_defects.h"
#include "transcription/drive_limit_rows.h"
#include "transcription/epigraph_rows.h"
#include "transcription/initial_guess.h"
#include "transcription/state_bounds.h"

namespace stsopt::transcription {
namespace {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;

// The initial guess at the nodes of every stage.
std::vector<double> InitialPointOf(const SpatialStages& stages, const InitialGuess& guess) {
  const VariableLayout& layout = stages.layout();
  const std::vector<double>& grid = stages.grid();
  const LagrangeBasis& aux_basis = stages.aux_basis();
  std::vector<double> x(layout.size());
  for (int k = 0; k < layout.intervals(); ++k) {
    const double h = grid[k + 1] - grid[k];
    for (int r = (k == 0 ? 0 : 1); r < stages.state_basis().size(); ++r) {
      const GuessPoint g = guess.At(stages.NodePosition(k, r));
      for (int i = 0; i < kNumSpatialStates; ++i) x[layout.state(layout.node(k, r), i)] = g.state[i];
    }
    // Inputs and z from the interval's middle; z's nodes get their own values.
    const GuessPoint middle = guess.At(grid[k] + 0.5 * h);
    for (int i = 0; i < kNumInputs; ++i) x[layout.input(k, i)] = middle.input[i];
    for (int m = 0; m < aux_basis.size(); ++m) {
      const GuessPoint g = guess.At(grid[k] + h * aux_basis.nodes()[m]);
      for (int d = 0; d < kNumDrives; ++d) x[layout.aux(k, d, m)] = g.aux[d];
    }
  }
  return x;
}

}  // namespace

CollocationProblem::CollocationProblem(const Scenario& scenario)
    : scenario_(scenario),
      stages_(scenario_),
      obstacles_(ObstaclesOn(scenario_, stages_.grid())) {
  // One guess per problem: its transfer time is the NLP's time scale, and it is the start.
  const InitialGuess guess(scenario_);
  units_ = CharacteristicScalesOf(scenario_, guess.transfer_time());
  initial_point_ = InitialPointOf(stages_, guess);

  grid_conflict_ = RestPointConflict(scenario_, stages_.grid(), obstacles_);
  // Before the rows: InterpolatedBoundRows checks against them.
  SetNodeBounds(scenario_, stages_, obstacles_, &variable_lower_, &variable_upper_);
  FixRestPoints(scenario_, layout(), &variable_lower_, &variable_upper_);
  AddRowFamilies();
  scaling_.constraints = rows_.row_scales();

  SetObjective();
  ComputeVariableScales();
  scaling_.objective = ObjectiveScale();
  rows_.BuildSparsity();
}

CollocationProblem::~CollocationProblem() = default;

void CollocationProblem::AddRowFamilies() {
  auto family = [this](std::unique_ptr<RowFamily> made) {
    families_.push_back(std::move(made));
    return families_.back().get();
  };
  RowFamily* defects = family(std::make_unique<CollocationDefects>(scenario_, stages_, units_));
  const std::vector<RowFamily*> at_each_point = {
      family(std::make_unique<EpigraphRows>(scenario_, stages_, units_)),
      family(std::make_unique<GridPowerRows>(scenario_, stages_, units_)),
      family(std::make_unique<TrolleySpeedRows>(scenario_, stages_, units_))};
  RowFamily* bounds = family(std::make_unique<InterpolatedBoundRows>(
      scenario_, stages_, obstacles_, units_, variable_lower_, variable_upper_, &grid_conflict_));

  const std::vector<double>& collocation = stages_.collocation_points();
  // The last Gauss point is not a node: its state is interpolated, so its bounds are rows.
  const StageSchedule schedule = {{{0.0}, at_each_point},
                                  {collocation, {defects}},
                                  {collocation, at_each_point},
                                  {{1.0}, at_each_point},
                                  {{collocation.back()}, {bounds}}};
  const VariableLayout& layout = stages_.layout();
  for (int k = 0; k < layout.intervals(); ++k) {
    stage_structure_.variable_begin.push_back(k == 0 ? 0 : layout.state(layout.node(k, 0), 0));
    stage_structure_.row_begin.push_back(rows_.num_rows());
    AddStageRows(schedule, k, &rows_);
  }
  // The end node, the last stage.
  stage_structure_.variable_begin.push_back(layout.state(layout.num_nodes() - 1, 0));
  stage_structure_.row_begin.push_back(rows_.num_rows());
  stage_structure_.variable_begin.push_back(layout.size());
  stage_structure_.row_begin.push_back(rows_.num_rows());
}

void CollocationProblem::SetObjective() {
  // alpha t_f / time_scale + (1 - alpha) E / energy_scale (stsopt::ObjectiveScales).
  const VariableLayout& layout = stages_.layout();
  objective_gradient_.assign(layout.size(), 0.0);
  const int last = layout.num_nodes() - 1;
  const double time_weight = scenario_.alpha / scenario_.objective.time_scale;
  const double energy_weight = (1.0 - scenario_.alpha) / scenario_.objective.energy_scale;
  objective_gradient_[layout.state(last, model::kTime)] = time_weight;
  objective_gradient_[layout.state(last, model::kTrolleyEnergy)] = energy_weight;
  objective_gradient_[layout.state(last, model::kHoistEnergy)] = energy_weight;
}

void CollocationProblem::ComputeVariableScales() {
  const VariableLayout& layout = stages_.layout();
  std::vector<double>& scales = scaling_.variables;
  scales.assign(layout.size(), 1.0);
  for (int node = 0; node < layout.num_nodes(); ++node)
    for (int i = 0; i < kNumSpatialStates; ++i) scales[layout.state(node, i)] = units_.State(i);
  for (int k = 0; k < layout.intervals(); ++k) {
    for (int i = 0; i < kNumInputs; ++i) scales[layout.input(k, i)] = units_.Input(i);
    for (int d = 0; d < kNumDrives; ++d)
      for (int m = 0; m < layout.aux_size(); ++m) scales[layout.aux(k, d, m)] = units_.Power(d);
  }
}

double CollocationProblem::ObjectiveScale() const {
  // The objective's size where the solver starts: the guess's time and |energy|, with the
  // energy kept from vanishing where regeneration balances it (1e-3 of the drives' scale).
  const VariableLayout& layout = stages_.layout();
  const std::vector<double>& x = initial_point_;
  const int last = layout.num_nodes() - 1;
  const double energy = std::fabs(x[layout.state(last, model::kTrolleyEnergy)] +
                                  x[layout.state(last, model::kHoistEnergy)]);
  const double floor = 1e-3 * units_.energy;
  return objective_gradient_[layout.state(last, model::kTime)] * x[layout.state(last, model::kTime)] +
         objective_gradient_[layout.state(last, model::kTrolleyEnergy)] * std::max(energy, floor);
}

void CollocationProblem::VariableBounds(double* lower, double* upper) const {
  std::copy(variable_lower_.begin(), variable_lower_.end(), lower);
  std::copy(variable_upper_.begin(), variable_upper_.end(), upper);
}

void CollocationProblem::ConstraintBounds(double* lower, double* upper) const {
  std::copy(rows_.row_lower().begin(), rows_.row_lower().end(), lower);
  std::copy(rows_.row_upper().begin(), rows_.row_upper().end(), upper);
}

void CollocationProblem::InitialPoint(double* x) const {
  std::copy(initial_point_.begin(), initial_point_.end(), x);
}

double CollocationProblem::Objective(const double* x) const {
  double f = 0.0;
  for (int i = 0; i < layout().size(); ++i) f += objective_gradient_[i] * x[i];
  return f;
}

void CollocationProblem::ObjectiveGradient(const double*, double* gradient) const {
  std::copy(objective_gradient_.begin(), objective_gradient_.end(), gradient);
}

void CollocationProblem::Constraints(const double* x, double* g) const {
  rows_.Constraints(x, g);
}

void CollocationProblem::JacobianValues(const double* x, double* values) const {
  rows_.JacobianValues(x, values);
}

void CollocationProblem::HessianValues(const double* x, double objective_factor,
                                       const double* multipliers, double* values) const {
  (void)objective_factor;  // the objective is linear
  rows_.HessianValues(x, multipliers, values);
}

double CollocationProblem::FinalTime(const double* x) const {
  return x[layout().state(layout().num_nodes() - 1, model::kTime)];
}

double CollocationProblem::FinalEnergy(const double* x, int drive) const {
  const int component = drive == model::kTrolleyDrive ? model::kTrolleyEnergy : model::kHoistEnergy;
  return x[layout().state(layout().num_nodes() - 1, component)];
}

}  // namespace stsopt::transcription
