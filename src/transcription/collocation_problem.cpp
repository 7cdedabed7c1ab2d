#include "transcription/collocation_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "transcription/boundary_conditions.h"
#include "transcription/collocation_defects.h"
#include "transcription/drive_limit_rows.h"
#include "transcription/epigraph_rows.h"
#include "transcription/guess_stretch.h"
#include "transcription/initial_guess.h"
#include "transcription/interval_duration_rows.h"
#include "transcription/phase_scales.h"
#include "transcription/resolution_bound.h"
#include "transcription/spatial_phase_guess.h"
#include "transcription/state_bounds.h"
#include "transcription/time_phase_guess.h"
#include "transcription/time_phase_rows.h"
#include "transcription/vertical_phase_guess.h"

namespace stsopt::transcription {
namespace {

using model::kNumDrives;
using model::kNumSpatialStates;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A time phase's number of variables (every time phase has the same grid size).
int TimePhaseSize(const Scenario& scenario) {
  const Discretization& d = scenario.discretization;
  return TimeLayout(d.time_intervals, d.degree, d.aux_degree, 0).size();
}

// The spatial phase: the paper's whole travel, or the grid between the time phases (after the
// lift, when there is one, and phase A).
SpatialStages SpatialPhaseOf(const Scenario& scenario, const PhasePlan& plan) {
  if (!plan.timed_ends) return SpatialStages(scenario);
  return SpatialStages(scenario, plan.spatial_grid,
                       (plan.hoist_lift ? 2 : 1) * TimePhaseSize(scenario));
}

// What every phase has at its points: the epigraph, grid power and trolley speed rows, then
// the move pieces' rows (the phase's interval 0 is the move's `first_interval`).
std::vector<std::unique_ptr<RowFamily>> PointFamilies(
    const Scenario& scenario, const PhaseStages& stages, const CharacteristicScales& units,
    const std::vector<std::unique_ptr<MovePiece>>& pieces, int first_interval) {
  std::vector<const MovePiece*> in_grid_power;
  for (const auto& piece : pieces) in_grid_power.push_back(piece.get());
  std::vector<std::unique_ptr<RowFamily>> made;
  made.push_back(std::make_unique<EpigraphRows>(scenario, stages, units));
  made.push_back(std::make_unique<GridPowerRows>(scenario, stages, units, std::move(in_grid_power),
                                                 first_interval));
  made.push_back(std::make_unique<TrolleySpeedRows>(scenario, stages, units));
  if (scenario.discretization.max_interval_periods)
    made.push_back(std::make_unique<IntervalDurationRows>(scenario, stages, units));
  for (const auto& piece : pieces)
    for (auto& family : piece->PointFamilies(scenario, stages, units, first_interval))
      made.push_back(std::move(family));
  return made;
}

}  // namespace

CollocationProblem::CollocationProblem(const Scenario& scenario)
    : scenario_(WithResolutionBound(scenario)),
      plan_(PlanPhases(scenario_)),
      stages_(SpatialPhaseOf(scenario_, plan_)),
      obstacles_(ObstaclesOn(scenario_, stages_.grid())) {
  num_variables_ = stages_.layout().end();
  if (plan_.timed_ends) {
    const int size = TimePhaseSize(scenario_);
    if (plan_.hoist_lift)
      hoist_lift_ = std::make_unique<TimeStages>(scenario_, 0, RestEnd::kFirst, plan_.lift);
    lift_off_ = std::make_unique<TimeStages>(scenario_, stages_.layout().begin() - size,
                                             plan_.hoist_lift ? RestEnd::kNeither : RestEnd::kFirst,
                                             plan_.lift_off);
    set_down_ = std::make_unique<TimeStages>(scenario_, stages_.layout().end(),
                                             plan_.hoist_lower ? RestEnd::kNeither : RestEnd::kLast,
                                             plan_.set_down);
    num_variables_ = set_down_->layout().end();
    if (plan_.hoist_lower) {
      hoist_lower_ = std::make_unique<TimeStages>(scenario_, num_variables_, RestEnd::kLast,
                                                  plan_.lower);
      num_variables_ = hoist_lower_->layout().end();
    }
  }
  // The pieces that span the move, their variables after the phases'.
  auto add = [this](auto piece) {
    const auto* added = piece.get();
    num_variables_ = piece->end();
    pieces_.push_back(std::move(piece));
    return added;
  };
  if (scenario_.drives.storage)
    store_ = add(std::make_unique<StoragePiece>(*scenario_.drives.storage, num_variables_,
                                                num_move_intervals()));
  if (scenario_.objective.peak_weight > 0.0)
    peak_ = add(std::make_unique<PeakPowerPiece>(num_variables_, scenario_.objective.peak_weight));
  // One guess per problem, the horizontal move's, between the top of the lift and the start
  // of the lowering. The fast move's transfer time is the NLP's time scale. With a resolution
  // bound the guess starts slower, toward the objective's own duration (ResolvedStretch):
  // the 40 t case without an `objective` block, at a bound of 0.5 and alpha 0.1-0.9, took
  // 550-724 cold iterations from the fast guess and 102-114 from the stretched one. Scaled by
  // the stretched time instead, it took 791 at alpha 0.5 where the fast scales take 204.
  const Scenario horizontal = HorizontalMove(scenario_);  // the guess keeps a reference
  const GuessTiming fast = GuessTimingOf(horizontal);
  units_ = CharacteristicScalesOf(scenario_, fast.transfer_time);
  const std::optional<double>& bound = scenario_.discretization.max_interval_periods;
  const InitialGuess guess(horizontal, bound ? ResolvedStretch(horizontal, fast, *bound, stages_,
                                                               {lift_off_.get(), set_down_.get()})
                                             : fast);
  if (timed_ends()) min_junction_speed_ = kJunctionSpeedShare * units_.speed();
  initial_point_.assign(num_variables_, 0.0);
  SetSpatialGuess(stages_, guess, &initial_point_);
  if (timed_ends()) {
    SetTimePhaseGuess(*lift_off_, guess, &initial_point_);
    SetTimePhaseGuess(*set_down_, guess, &initial_point_);
    // The vertical phases at the hoist's guessed speed, the others after the lift.
    const double hoist_speed = GuessedHoistSpeed(scenario_, units_);
    GuessEnd lifted;
    if (hoist_lift_) lifted = SetVerticalGuess(scenario_, *hoist_lift_, hoist_speed, {},
                                               &initial_point_);
    for (const VariableLayout* layout : {&lift_off_->layout(), &stages_.layout(),
                                         &set_down_->layout()})
      ShiftGuess(*layout, lifted, &initial_point_);
    if (hoist_lower_)
      SetVerticalGuess(scenario_, *hoist_lower_, hoist_speed,
                       GuessEndOf(set_down_->layout(), initial_point_), &initial_point_);
  }

  // In order, so that a piece's guess reads the grid power with the guesses before it.
  const MoveGuess move{num_move_intervals(), [this](int move_interval, double tau) {
                         return GridPowerAt(initial_point_.data(), move_interval, tau);
                       }};
  for (const auto& piece : pieces_) piece->SetGuess(move, &initial_point_);

  grid_conflict_ = timed_ends() ? plan_.conflict
                                : RestPointConflict(scenario_, stages_.grid(), obstacles_);
  // Before the rows: InterpolatedBoundRows checks against them.
  SetBounds();
  AddRowFamilies();
  scaling_.constraints = rows_.row_scales();

  SetObjective();
  ComputeVariableScales();
  scaling_.objective = ObjectiveScale();
  rows_.BuildSparsity();
  for (const auto& piece : pieces_)
    if (piece->CouplesStages()) stage_structure_ = {};
}

CollocationProblem::~CollocationProblem() = default;

void CollocationProblem::SetBounds() {
  variable_lower_.assign(num_variables_, -kInf);
  variable_upper_.assign(num_variables_, kInf);
  SetNodeBounds(scenario_, stages_, obstacles_, &variable_lower_, &variable_upper_);
  for (const auto& piece : pieces_) piece->SetBounds(&variable_lower_, &variable_upper_);
  if (!timed_ends()) {
    FixRestPoints(scenario_, layout(), &variable_lower_, &variable_upper_);
    return;
  }
  for (Phase phase : PhasesInOrder())
    if (const TimeStages* time_phase = TimePhase(phase))
      SetTimeNodeBounds(scenario_, *time_phase, &variable_lower_, &variable_upper_);
  FixTimedEnds(scenario_,
               {hoist_lift_.get(), lift_off_.get(), &stages_, set_down_.get(), hoist_lower_.get()},
               min_junction_speed_, &variable_lower_, &variable_upper_);
}

void CollocationProblem::AddRowFamilies() {
  auto keep = [this](std::vector<std::unique_ptr<RowFamily>> made) {
    std::vector<RowFamily*> kept;
    for (auto& family : made) {
      kept.push_back(family.get());
      families_.push_back(std::move(family));
    }
    return kept;
  };
  auto family = [this](std::unique_ptr<RowFamily> made) {
    families_.push_back(std::move(made));
    return families_.back().get();
  };
  const std::vector<double>& collocation = stages_.collocation_points();
  // The spatial phase's schedule. The last Gauss point is not a node: its state is
  // interpolated, so its bounds are rows.
  RowFamily* defects = family(std::make_unique<CollocationDefects>(scenario_, stages_, units_));
  const std::vector<RowFamily*> spatial_points =
      keep(PointFamilies(scenario_, stages_, units_, pieces_, FirstMoveInterval(kSpatialPhase)));
  RowFamily* bounds = family(std::make_unique<InterpolatedBoundRows>(
      scenario_, stages_, obstacles_, units_, variable_lower_, variable_upper_, &grid_conflict_));
  const StageSchedule spatial = {{{0.0}, spatial_points},
                                 {collocation, {defects}},
                                 {collocation, spatial_points},
                                 {{1.0}, spatial_points},
                                 {{collocation.back()}, {bounds}}};
  // A time phase's: the same steps in t, and the equal durations.
  auto time_schedule = [&](const TimeStages& phase, int first) {
    const std::vector<RowFamily*> points =
        keep(PointFamilies(scenario_, phase, units_, pieces_, first));
    std::vector<RowFamily*> at_start = points;
    at_start.push_back(family(std::make_unique<EqualDurationRows>(phase, units_)));
    RowFamily* time_defects =
        family(std::make_unique<TimeCollocationDefects>(scenario_, phase, units_));
    RowFamily* time_bounds = family(std::make_unique<TimeBoundRows>(
        scenario_, phase, units_, variable_lower_, variable_upper_));
    return StageSchedule{{{0.0}, at_start},
                         {collocation, {time_defects}},
                         {collocation, points},
                         {{1.0}, points},
                         {{collocation.back()}, {time_bounds}}};
  };
  auto stage = [this](int variable_begin) {
    stage_structure_.variable_begin.push_back(variable_begin);
    stage_structure_.row_begin.push_back(rows_.num_rows());
  };
  const VariableLayout* previous = nullptr;
  bool previous_spatial = false;
  for (Phase phase : PhasesInOrder()) {
    const TimeStages* time_phase = TimePhase(phase);
    const VariableLayout& layout = time_phase ? time_phase->layout() : stages_.layout();
    const StageSchedule schedule =
        time_phase ? time_schedule(*time_phase, FirstMoveInterval(phase)) : spatial;
    if (previous_spatial) {
      // The spatial end node, a stage of its own with the rows joining it to C.
      stage(previous->state(previous->num_nodes() - 1, 0));
      AddJunctionRows(*previous, previous->num_nodes() - 1, layout, 0, units_, &rows_);
    }
    for (int k = 0; k < layout.intervals(); ++k) {
      // A time phase's end node opens the next phase's first stage, with the joining rows.
      const bool joins = k == 0 && previous != nullptr && !previous_spatial;
      stage(joins ? previous->state(previous->num_nodes() - 1, 0)
                  : layout.state(layout.node(k, 0), 0));
      if (joins) AddJunctionRows(*previous, previous->num_nodes() - 1, layout, 0, units_, &rows_);
      AddStageRows(schedule, k, &rows_);
    }
    previous = &layout;
    previous_spatial = time_phase == nullptr;
  }
  // The last phase's end node, the last stage.
  stage(previous->state(previous->num_nodes() - 1, 0));
  stage(num_variables_);
}

std::vector<CollocationProblem::Phase> CollocationProblem::PhasesInOrder() const {
  if (!timed_ends()) return {kSpatialPhase};
  std::vector<Phase> phases;
  if (hoist_lift_) phases.push_back(kHoistLift);
  phases.insert(phases.end(), {kLiftOff, kSpatialPhase, kSetDown});
  if (hoist_lower_) phases.push_back(kHoistLower);
  return phases;
}

const TimeStages* CollocationProblem::TimePhase(Phase phase) const {
  switch (phase) {
    case kHoistLift: return hoist_lift_.get();
    case kLiftOff: return lift_off_.get();
    case kSetDown: return set_down_.get();
    case kHoistLower: return hoist_lower_.get();
    default: return nullptr;
  }
}

int CollocationProblem::FinalState(int component) const {
  const TimeStages* last = TimePhase(PhasesInOrder().back());
  const VariableLayout& final_layout = last ? last->layout() : layout();
  return final_layout.state(final_layout.num_nodes() - 1, component);
}

int CollocationProblem::num_move_intervals() const {
  int intervals = 0;
  for (Phase phase : PhasesInOrder()) {
    const TimeStages* time_phase = TimePhase(phase);
    intervals += time_phase ? time_phase->intervals() : stages_.intervals();
  }
  return intervals;
}

int CollocationProblem::FirstMoveInterval(Phase phase) const {
  int first = 0;
  for (Phase before : PhasesInOrder()) {
    if (before == phase) break;
    const TimeStages* time_phase = TimePhase(before);
    first += time_phase ? time_phase->intervals() : stages_.intervals();
  }
  return first;
}

CollocationProblem::PhaseInterval CollocationProblem::PhaseIntervalOf(int k) const {
  const std::vector<Phase> phases = PhasesInOrder();
  for (Phase phase : phases) {
    const TimeStages* time_phase = TimePhase(phase);
    const int intervals = time_phase ? time_phase->intervals() : stages_.intervals();
    if (k < intervals || phase == phases.back()) return {phase, k};
    k -= intervals;
  }
  return {kSpatialPhase, k};  // not reached: the last phase takes what is left
}

void CollocationProblem::MoveStateAt(const double* x, int move_interval, double tau,
                                     double* state) const {
  const PhaseInterval at = PhaseIntervalOf(move_interval);
  if (const TimeStages* time_phase = TimePhase(at.phase))
    return time_phase->StateAt(x, at.interval, tau, state);
  stages_.StateAt(x, at.interval, tau, state);
  const std::vector<double>& grid = stages_.grid();
  const int k = at.interval;
  state[kTimePosition] = tau == 1.0 ? grid[k + 1] : grid[k] + (grid[k + 1] - grid[k]) * tau;
}

void CollocationProblem::MoveInputsOf(const double* x, int move_interval, double* inputs) const {
  const PhaseInterval at = PhaseIntervalOf(move_interval);
  if (const TimeStages* time_phase = TimePhase(at.phase))
    return time_phase->InputsOf(x, at.interval, inputs);
  stages_.InputsOf(x, at.interval, inputs);
}

void CollocationProblem::MoveAuxAt(const double* x, int move_interval, double tau,
                                   double* aux) const {
  const PhaseInterval at = PhaseIntervalOf(move_interval);
  if (const TimeStages* time_phase = TimePhase(at.phase))
    return time_phase->AuxAt(x, at.interval, tau, aux);
  stages_.AuxAt(x, at.interval, tau, aux);
}

double CollocationProblem::MoveTimeRate(const double* x, int move_interval, double tau) const {
  const PhaseInterval at = PhaseIntervalOf(move_interval);
  if (const TimeStages* time_phase = TimePhase(at.phase))
    return time_phase->Duration(x, at.interval);
  double slope[kNumSpatialStates];
  stages_.StateSlopeAt(x, at.interval, tau, slope);
  return stages_.length(at.interval) * slope[model::kTime];
}

void CollocationProblem::SetObjective() {
  // alpha t_f / time_scale + (1 - alpha) E / energy_scale (stsopt::ObjectiveScales).
  objective_gradient_.assign(num_variables_, 0.0);
  const double time_weight = scenario_.alpha / scenario_.objective.time_scale;
  const double energy_weight = (1.0 - scenario_.alpha) / scenario_.objective.energy_scale;
  // The auxiliaries draw the whole move: their energy, auxiliary_power t_f, is time's.
  objective_gradient_[FinalState(model::kTime)] =
      time_weight + energy_weight * scenario_.drives.auxiliary_power;
  objective_gradient_[FinalState(model::kTrolleyEnergy)] = energy_weight;
  objective_gradient_[FinalState(model::kHoistEnergy)] = energy_weight;
  for (const auto& piece : pieces_) piece->AddObjectiveGradient(energy_weight, &objective_gradient_);
}

double CollocationProblem::GridPowerAt(const double* x, int move_interval, double tau) const {
  double z[kNumDrives];
  MoveAuxAt(x, move_interval, tau, z);
  double power = z[0] + z[1] + scenario_.drives.auxiliary_power;
  for (const auto& piece : pieces_)
    for (const auto& [variable, weight] : piece->GridPowerTerm(move_interval, tau))
      power += weight * x[variable];
  return power;
}

void CollocationProblem::ComputeVariableScales() {
  std::vector<double>& scales = scaling_.variables;
  scales.assign(num_variables_, 1.0);
  SetSpatialPhaseScales(stages_, units_, &scales);
  for (const auto& piece : pieces_) piece->SetScales(units_, &scales);
  for (Phase phase : PhasesInOrder())
    if (const TimeStages* time_phase = TimePhase(phase))
      SetTimePhaseScales(*time_phase, units_, &scales);
}

double CollocationProblem::ObjectiveScale() const {
  // The objective's size where the solver starts: the guess's time and |energy|, with the
  // energy kept from vanishing where regeneration balances it (1e-3 of the drives' scale).
  const std::vector<double>& x = initial_point_;
  const double energy = std::fabs(x[FinalState(model::kTrolleyEnergy)] +
                                  x[FinalState(model::kHoistEnergy)]);
  const double floor = 1e-3 * units_.energy;
  // The pieces' terms at the guess, kept from vanishing likewise.
  double pieces = 0.0;
  for (const auto& piece : pieces_)
    pieces += piece->ObjectiveScaleShare(objective_gradient_, x, floor, units_);
  return objective_gradient_[FinalState(model::kTime)] * x[FinalState(model::kTime)] +
         objective_gradient_[FinalState(model::kTrolleyEnergy)] * std::max(energy, floor) + pieces;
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
  for (int i = 0; i < num_variables_; ++i) f += objective_gradient_[i] * x[i];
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
  return x[FinalState(model::kTime)];
}

double CollocationProblem::FinalEnergy(const double* x, int drive) const {
  const int component = drive == model::kTrolleyDrive ? model::kTrolleyEnergy : model::kHoistEnergy;
  return x[FinalState(component)];
}

}  // namespace stsopt::transcription
