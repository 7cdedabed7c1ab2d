#include "transcription/collocation_problem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>

#include "transcription/gauss_legendre.h"
#include "transcription/grid.h"
#include "transcription/initial_guess.h"
#include "transcription/model_functions.h"

namespace stsopt::transcription {
namespace {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> StateNodes(const std::vector<double>& collocation) {
  std::vector<double> nodes{0.0};
  nodes.insert(nodes.end(), collocation.begin(), collocation.end() - 1);
  nodes.push_back(1.0);
  return nodes;
}

std::vector<double> AuxNodes(int aux_degree) {
  if (aux_degree == 0) return {0.5};
  std::vector<double> nodes(aux_degree + 1);
  for (int m = 0; m <= aux_degree; ++m) nodes[m] = static_cast<double>(m) / aux_degree;
  return nodes;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
VariableLayout::VariableLayout(int intervals, int degree, int aux_degree)
    : intervals_(intervals), degree_(degree), aux_degree_(aux_degree) {
  // Per interval: inputs, z_T and z_H coefficients, then the states of nodes 1..d.
  block_ = kNumInputs + kNumDrives * (aux_degree + 1) + degree * kNumSpatialStates;
  size_ = kNumSpatialStates + intervals * block_;
}

int VariableLayout::state(int node, int component) const {
  if (node == 0) return component;
  const int interval = (node - 1) / degree_;
  const int r = node - interval * degree_;  // 1..d
  return block_start(interval) + kNumInputs + kNumDrives * aux_size() +
         (r - 1) * kNumSpatialStates + component;
}

int VariableLayout::input(int interval, int which) const { return block_start(interval) + which; }

int VariableLayout::aux(int interval, int drive, int coefficient) const {
  return block_start(interval) + kNumInputs + drive * aux_size() + coefficient;
}

// ---------------------------------------------------------------------------------------------
struct CollocationProblem::Term {
  const PointFunction* function = nullptr;
  std::vector<LinearCombination> inputs;                   // per function input
  std::vector<std::vector<std::pair<int, double>>> rows;  // per output: (row, scale)
  struct Scatter {
    int source;  // index into the dense Jacobian / Hessian of the point function
    int slot;    // index into the NLP's values
    double coefficient;
  };
  std::vector<Scatter> jacobian_scatter, hessian_scatter;

  void Gather(const double* x, double* w) const {
    for (size_t a = 0; a < inputs.size(); ++a) {
      double sum = 0.0;
      for (const auto& [variable, weight] : inputs[a]) sum += weight * x[variable];
      w[a] = sum;
    }
  }
};

CollocationProblem::CollocationProblem(const Scenario& scenario)
    : scenario_(scenario),
      layout_(scenario.discretization.intervals, scenario.discretization.degree,
              scenario.discretization.aux_degree),
      grid_(GridOf(scenario)),
      obstacles_(ObstaclesOn(scenario, grid_)),
      collocation_points_(GaussLegendrePoints(scenario.discretization.degree)),
      state_basis_(StateNodes(collocation_points_)),
      aux_basis_(AuxNodes(scenario.discretization.aux_degree)),
      units_(CharacteristicScalesOf(scenario)) {
  left_side_ = MakePointFunction(LeftSideFunction{});
  right_side_ = MakePointFunction(RightSideFunction{scenario.crane});
  powers_ = MakePointFunction(PowersFunction{});
  trolley_speed_ = MakePointFunction(TrolleySpeedFunction{});
  grid_conflict_ = RestPointConflict();
  ComputeVariableBounds();  // before the rows: AddInterpolatedBoundRows checks against them

  for (int k = 0; k < layout_.intervals(); ++k) {
    AddEpigraphRows(k, 0.0);
    AddCollocationRows(k);
    for (double tau : collocation_points_) AddEpigraphRows(k, tau);
    AddEpigraphRows(k, 1.0);
    // The last Gauss point is not a node: its state is interpolated, so its bounds are rows.
    AddInterpolatedBoundRows(k, collocation_points_.back());
  }

  // alpha t_f / time_scale + (1 - alpha) E / energy_scale (stsopt::ObjectiveScales).
  objective_gradient_.assign(layout_.size(), 0.0);
  const int last = layout_.num_nodes() - 1;
  const double time_weight = scenario_.alpha / scenario_.objective.time_scale;
  const double energy_weight = (1.0 - scenario_.alpha) / scenario_.objective.energy_scale;
  objective_gradient_[layout_.state(last, model::kTime)] = time_weight;
  objective_gradient_[layout_.state(last, model::kTrolleyEnergy)] = energy_weight;
  objective_gradient_[layout_.state(last, model::kHoistEnergy)] = energy_weight;
  ComputeVariableScales();
  scaling_.objective = ObjectiveScale();

  BuildSparsity();
}

CollocationProblem::~CollocationProblem() = default;

int CollocationProblem::AddRow(double lower, double upper, double scale) {
  row_lower_.push_back(lower);
  row_upper_.push_back(upper);
  scaling_.constraints.push_back(scale);
  return static_cast<int>(row_lower_.size()) - 1;
}

void CollocationProblem::AddLinear(int row, const LinearCombination& combination, double scale) {
  for (const auto& [variable, weight] : combination) linear_.push_back({row, variable, scale * weight});
}

CollocationProblem::LinearCombination CollocationProblem::StateCombination(int interval,
                                                                           double tau,
                                                                           int component) const {
  const std::vector<double> w = state_basis_.Values(tau);
  LinearCombination c;
  for (int r = 0; r < state_basis_.size(); ++r)
    if (w[r] != 0.0) c.emplace_back(layout_.state(layout_.node(interval, r), component), w[r]);
  return c;
}

CollocationProblem::LinearCombination CollocationProblem::SlopeCombination(int interval,
                                                                           double tau,
                                                                           int component) const {
  const double h = grid_[interval + 1] - grid_[interval];
  const std::vector<double> w = state_basis_.Derivatives(tau);
  LinearCombination c;
  for (int r = 0; r < state_basis_.size(); ++r)
    if (w[r] != 0.0) c.emplace_back(layout_.state(layout_.node(interval, r), component), w[r] / h);
  return c;
}

CollocationProblem::LinearCombination CollocationProblem::AuxCombination(int interval, double tau,
                                                                         int drive) const {
  const std::vector<double> w = aux_basis_.Values(tau);
  LinearCombination c;
  for (int m = 0; m < aux_basis_.size(); ++m)
    if (w[m] != 0.0) c.emplace_back(layout_.aux(interval, drive, m), w[m]);
  return c;
}

void CollocationProblem::AddCollocationRows(int interval) {
  // Rows h * (dx_p * s' - f) = 0: scaled by the interval length so that their gradients stay
  // of order one as the grid is refined.
  const double h = grid_[interval + 1] - grid_[interval];
  for (double tau : collocation_points_) {
    std::vector<std::vector<std::pair<int, double>>> rows(kNumSpatialStates);
    for (int i = 0; i < kNumSpatialStates; ++i)
      rows[i] = {{AddRow(0.0, 0.0, units_.CollocationRow(i)), 1.0}};

    Term left;
    left.function = left_side_.get();
    left.inputs.push_back(StateCombination(interval, tau, model::kSpatialSpeed));
    for (int i = 0; i < kNumSpatialStates; ++i)
      left.inputs.push_back(SlopeCombination(interval, tau, i));
    left.rows = rows;
    for (auto& output : left.rows) output[0].second = h;

    Term right;
    right.function = right_side_.get();
    for (int i = 0; i < kNumSpatialStates; ++i)
      right.inputs.push_back(StateCombination(interval, tau, i));
    for (int i = 0; i < kNumInputs; ++i) right.inputs.push_back({{layout_.input(interval, i), 1.0}});
    for (int d = 0; d < kNumDrives; ++d) right.inputs.push_back(AuxCombination(interval, tau, d));
    right.rows = rows;
    for (auto& output : right.rows) output[0].second = -h;

    terms_.push_back(std::move(left));
    terms_.push_back(std::move(right));
  }
}

void CollocationProblem::AddEpigraphRows(int interval, double tau) {
  // z >= P and z >= gamma P, i.e. z >= max(P, gamma P), for each drive.
  Term powers;
  powers.function = powers_.get();
  for (int i = 0; i < kNumSpatialStates; ++i)
    powers.inputs.push_back(StateCombination(interval, tau, i));
  for (int i = 0; i < kNumInputs; ++i) powers.inputs.push_back({{layout_.input(interval, i), 1.0}});
  powers.rows.resize(kNumDrives);
  const double gammas[kNumDrives] = {scenario_.regeneration.trolley, scenario_.regeneration.hoist};
  for (int d = 0; d < kNumDrives; ++d) {
    const LinearCombination z = AuxCombination(interval, tau, d);
    const int consumed = AddRow(0.0, kInf, units_.Power(d));
    AddLinear(consumed, z, 1.0);
    powers.rows[d].emplace_back(consumed, -1.0);
    if (gammas[d] != 1.0) {  // with gamma = 1 both rows are the same row
      const int regenerated = AddRow(0.0, kInf, units_.Power(d));
      AddLinear(regenerated, z, 1.0);
      if (gammas[d] != 0.0) powers.rows[d].emplace_back(regenerated, -gammas[d]);
    }
  }
  // limits.trolley_power, hoist_power: -P_max <= P <= P_max on the same outputs.
  const Limits& limits = scenario_.limits;
  const std::optional<double> power_limits[kNumDrives] = {limits.trolley_power,
                                                          limits.hoist_power};
  for (int d = 0; d < kNumDrives; ++d) {
    if (!power_limits[d]) continue;
    powers.rows[d].emplace_back(AddRow(-*power_limits[d], *power_limits[d], units_.Power(d)), 1.0);
  }
  terms_.push_back(std::move(powers));
  AddGridPowerRow(interval, tau);
  AddTrolleySpeedRow(interval, tau);
}

void CollocationProblem::AddGridPowerRow(int interval, double tau) {
  // z_T + z_H <= limits.grid_power, linear in z. A z of degree q <= 1 is largest at an end of
  // the interval, so the rows there hold it at every point in between (and a row at a
  // collocation point would repeat them, a linearly dependent active set); higher degrees get
  // a row at each epigraph point.
  if (!scenario_.limits.grid_power) return;
  const int aux_degree = scenario_.discretization.aux_degree;
  if (aux_degree == 0 && tau != 0.0) return;
  if (aux_degree == 1 && tau != 0.0 && tau != 1.0) return;
  const int row = AddRow(-kInf, *scenario_.limits.grid_power, units_.GridPower());
  for (int d = 0; d < kNumDrives; ++d) AddLinear(row, AuxCombination(interval, tau, d), 1.0);
}

void CollocationProblem::AddTrolleySpeedRow(int interval, double tau) {
  // -v_max <= dx_T/dt <= v_max. The speed depends on the state alone, so an interval's end is
  // the next one's start (one row, not two), and the rest points, where every state entering
  // it is fixed at rest, need none.
  if (!scenario_.limits.trolley_speed || tau == 1.0 || (interval == 0 && tau == 0.0)) return;
  const double limit = *scenario_.limits.trolley_speed;
  Term speed;
  speed.function = trolley_speed_.get();
  for (int component : TrolleySpeedFunction::kStates)
    speed.inputs.push_back(StateCombination(interval, tau, component));
  speed.rows = {{{AddRow(-limit, limit, units_.speed()), 1.0}}};
  terms_.push_back(std::move(speed));
}

void CollocationProblem::StateBounds(double max_depth, int component, double* lower,
                                     double* upper) const {
  const Limits& limits = scenario_.limits;
  *lower = -kInf;
  *upper = kInf;
  switch (component) {
    case model::kTime:
    case model::kSpatialSpeed:
      *lower = 0.0;
      break;
    case model::kSpatialDepth:
      *lower = limits.min_depth;
      *upper = max_depth;
      break;
    case model::kSpatialRope:
      *lower = limits.rope_length.min;
      *upper = limits.rope_length.max;
      break;
    case model::kSpatialSway:
      *lower = -limits.sway_angle;
      *upper = limits.sway_angle;
      break;
    case model::kSpatialRopeRate:
      if (limits.hoist_speed) {
        *lower = -*limits.hoist_speed;
        *upper = *limits.hoist_speed;
      }
      break;
    default:
      break;
  }
}

double CollocationProblem::InterpolatedMaxDepth(int interval, double tau) const {
  // The moving payload keeps limits.clearance, the rest points need not (see Limits). Next to a
  // rest point the interpolated state leans on the fixed rest node with weight w, so the margin
  // is asked for only in the share 1 - w (w clipped to [0, 1]) the moving nodes carry: a rest
  // point on the stack top and moving nodes at h - s - clearance always meet it. The full margin
  // would force the d = 1 midpoint's other node down to h - s - 2 clearance.
  const double height = obstacles_.within_interval[interval];
  double share = 1.0;
  int rest_node = -1;
  if (interval == 0) rest_node = 0;
  if (interval == layout_.intervals() - 1) rest_node = state_basis_.size() - 1;
  if (rest_node >= 0) share = 1.0 - std::clamp(state_basis_.Values(tau)[rest_node], 0.0, 1.0);
  const double margin = height > 0.0 ? share * scenario_.limits.clearance : 0.0;
  return scenario_.rail_height - height - margin;
}

void CollocationProblem::AddInterpolatedBoundRows(int interval, double tau) {
  static const char* const kStateNames[kNumSpatialStates] = {
      "t", "dx_p", "y_p", "dy_p", "l", "dl", "theta", "dtheta", "E_T", "E_H"};
  const std::vector<double>& lower = variable_lower_;
  const std::vector<double>& upper = variable_upper_;
  const double max_depth = InterpolatedMaxDepth(interval, tau);
  for (int i = 0; i < kNumSpatialStates; ++i) {
    double lo, hi;
    StateBounds(max_depth, i, &lo, &hi);
    if (lo == -kInf && hi == kInf) continue;
    // What the nodes' own bounds allow at tau: the row is implied when that lies within it,
    // and can never be met when the two do not meet (this row is the only one on the state's
    // value in the interval, so that check is exact).
    const LinearCombination c = StateCombination(interval, tau, i);
    double implied_lo = 0.0, implied_hi = 0.0;
    for (const auto& [variable, weight] : c) {
      const double a = weight * lower[variable], b = weight * upper[variable];
      implied_lo += std::isnan(a) ? -kInf : std::min(a, b);
      implied_hi += std::isnan(b) ? kInf : std::max(a, b);
    }
    if (implied_lo >= lo && implied_hi <= hi) continue;
    if ((implied_hi < lo || implied_lo > hi) && grid_conflict_.empty()) {
      char message[500];
      std::snprintf(message, sizeof(message),
                    "discretization: in the grid interval [%.6g, %.6g] %s at the last "
                    "collocation point must lie in [%.6g, %.6g], but its node bounds only allow "
                    "[%.6g, %.6g] there (degree %d); use another degree or grid, or leave more "
                    "room between limits.min_depth and the stack tops less limits.clearance",
                    grid_[interval], grid_[interval + 1], kStateNames[i], lo, hi, implied_lo,
                    implied_hi, layout_.degree());
      grid_conflict_ = message;
    }
    AddLinear(AddRow(lo, hi, units_.State(i)), c, 1.0);
  }
}

void CollocationProblem::VariableBounds(double* lower, double* upper) const {
  std::copy(variable_lower_.begin(), variable_lower_.end(), lower);
  std::copy(variable_upper_.begin(), variable_upper_.end(), upper);
}

void CollocationProblem::ComputeVariableBounds() {
  std::vector<double>& lower = variable_lower_;
  std::vector<double>& upper = variable_upper_;
  lower.assign(layout_.size(), -kInf);
  upper.assign(layout_.size(), kInf);
  const Limits& limits = scenario_.limits;
  for (int k = 0; k < layout_.intervals(); ++k) {
    lower[layout_.input(k, model::kTrolleyForce)] = limits.trolley_force.min;
    upper[layout_.input(k, model::kTrolleyForce)] = limits.trolley_force.max;
    lower[layout_.input(k, model::kHoistForce)] = limits.hoist_force.min;
    upper[layout_.input(k, model::kHoistForce)] = limits.hoist_force.max;
  }
  for (int k = 0; k < layout_.intervals(); ++k) {
    for (int r = (k == 0 ? 0 : 1); r < state_basis_.size(); ++r) {
      const double max_depth = NodeMaxDepth(k, r);
      const int node = layout_.node(k, r);
      for (int i = 0; i < kNumSpatialStates; ++i)
        StateBounds(max_depth, i, &lower[layout_.state(node, i)], &upper[layout_.state(node, i)]);
    }
  }
  // At rest at both ends, rope length equal to depth; time and energies start at zero. The
  // rest depths replace the depth bounds there: they need not keep limits.clearance (see
  // Limits), and RestPointConflict has checked that they clear the stacks beside them.
  auto fix = [&](int node, int component, double value) {
    lower[layout_.state(node, component)] = upper[layout_.state(node, component)] = value;
  };
  const int last = layout_.num_nodes() - 1;
  for (int i = 0; i < kNumSpatialStates; ++i) fix(0, i, 0.0);
  fix(0, model::kSpatialDepth, scenario_.start.depth);
  fix(0, model::kSpatialRope, scenario_.start.depth);
  for (int i : {model::kSpatialSpeed, model::kSpatialDepthRate, model::kSpatialRopeRate,
                model::kSpatialSway, model::kSpatialSwayRate})
    fix(last, i, 0.0);
  fix(last, model::kSpatialDepth, scenario_.end.depth);
  fix(last, model::kSpatialRope, scenario_.end.depth);
}

void CollocationProblem::ComputeVariableScales() {
  std::vector<double>& scales = scaling_.variables;
  scales.assign(layout_.size(), 1.0);
  for (int node = 0; node < layout_.num_nodes(); ++node)
    for (int i = 0; i < kNumSpatialStates; ++i) scales[layout_.state(node, i)] = units_.State(i);
  for (int k = 0; k < layout_.intervals(); ++k) {
    for (int i = 0; i < kNumInputs; ++i) scales[layout_.input(k, i)] = units_.Input(i);
    for (int d = 0; d < kNumDrives; ++d)
      for (int m = 0; m < aux_basis_.size(); ++m) scales[layout_.aux(k, d, m)] = units_.Power(d);
  }
}

double CollocationProblem::ObjectiveScale() const {
  // The objective's size where the solver starts: the guess's time and |energy|, with the
  // energy kept from vanishing where regeneration balances it (1e-3 of the drives' scale).
  std::vector<double> x(layout_.size());
  InitialPoint(x.data());
  const int last = layout_.num_nodes() - 1;
  const double energy = std::fabs(x[layout_.state(last, model::kTrolleyEnergy)] +
                                  x[layout_.state(last, model::kHoistEnergy)]);
  const double floor = 1e-3 * units_.energy;
  return objective_gradient_[layout_.state(last, model::kTime)] * x[layout_.state(last, model::kTime)] +
         objective_gradient_[layout_.state(last, model::kTrolleyEnergy)] * std::max(energy, floor);
}

double CollocationProblem::NodePosition(int interval, int r) const {
  // The end node is the next grid point exactly, so stack edges on grid points stay exact.
  if (r == state_basis_.size() - 1) return grid_[interval + 1];
  return grid_[interval] + (grid_[interval + 1] - grid_[interval]) * state_basis_.nodes()[r];
}

double CollocationProblem::NodeMaxDepth(int interval, int r) const {
  // Grid points clear the stacks on both sides of them, points inside an interval the stacks
  // in it (see grid_obstacles.h).
  if (r == 0) return scenario_.SafeDepthOver(obstacles_.around_point[interval]);
  if (r == state_basis_.size() - 1)
    return scenario_.SafeDepthOver(obstacles_.around_point[interval + 1]);
  return scenario_.SafeDepthOver(obstacles_.within_interval[interval]);
}

std::string CollocationProblem::RestPointConflict() const {
  // A rest point deeper than the top of a stack that reaches into its interval would be joined
  // to the next grid point through that stack: no bound of ours could stop it.
  const int last = layout_.intervals();
  const struct {
    const char* name;
    const RestPoint& point;
    double obstacle;
    double from, to;
  } ends[] = {{"start", scenario_.start, obstacles_.around_point[0], grid_[0], grid_[1]},
              {"end", scenario_.end, obstacles_.around_point[last], grid_[last - 1], grid_[last]}};
  for (const auto& end : ends) {
    const double room = scenario_.rail_height - end.obstacle;
    if (end.point.depth > room) {
      char message[400];
      std::snprintf(message, sizeof(message),
                    "discretization: the %s depth %.6g is below the top of a stack (height "
                    "%.6g) that reaches into the grid interval [%.6g, %.6g] next to it, so the "
                    "payload would cut through it; use more intervals or another grid",
                    end.name, end.point.depth, end.obstacle, end.from, end.to);
      return message;
    }
  }
  return "";
}

void CollocationProblem::ConstraintBounds(double* lower, double* upper) const {
  std::copy(row_lower_.begin(), row_lower_.end(), lower);
  std::copy(row_upper_.begin(), row_upper_.end(), upper);
}

void CollocationProblem::InitialPoint(double* x) const {
  const InitialGuess guess(scenario_);
  for (int k = 0; k < layout_.intervals(); ++k) {
    const double h = grid_[k + 1] - grid_[k];
    for (int r = (k == 0 ? 0 : 1); r < state_basis_.size(); ++r) {
      const GuessPoint g = guess.At(NodePosition(k, r));
      for (int i = 0; i < kNumSpatialStates; ++i) x[layout_.state(layout_.node(k, r), i)] = g.state[i];
    }
    // Inputs and z from the interval's middle; z's nodes get their own values.
    const GuessPoint middle = guess.At(grid_[k] + 0.5 * h);
    for (int i = 0; i < kNumInputs; ++i) x[layout_.input(k, i)] = middle.input[i];
    for (int m = 0; m < aux_basis_.size(); ++m) {
      const GuessPoint g = guess.At(grid_[k] + h * aux_basis_.nodes()[m]);
      for (int d = 0; d < kNumDrives; ++d) x[layout_.aux(k, d, m)] = g.aux[d];
    }
  }
}

double CollocationProblem::Objective(const double* x) const {
  double f = 0.0;
  for (int i = 0; i < layout_.size(); ++i) f += objective_gradient_[i] * x[i];
  return f;
}

void CollocationProblem::ObjectiveGradient(const double*, double* gradient) const {
  std::copy(objective_gradient_.begin(), objective_gradient_.end(), gradient);
}

void CollocationProblem::Constraints(const double* x, double* g) const {
  std::fill(g, g + num_constraints(), 0.0);
  for (const LinearEntry& e : linear_) g[e.row] += e.coefficient * x[e.variable];
  double w[32], out[32];
  for (const Term& term : terms_) {
    term.Gather(x, w);
    term.function->Value(w, out);
    for (size_t o = 0; o < term.rows.size(); ++o)
      for (const auto& [row, scale] : term.rows[o]) g[row] += scale * out[o];
  }
}

void CollocationProblem::JacobianValues(const double* x, double* values) const {
  std::fill(values, values + jacobian_pattern_.size(), 0.0);
  for (size_t e = 0; e < linear_.size(); ++e) values[linear_slots_[e]] += linear_[e].coefficient;
  double w[32], out[32], jacobian[32 * 32];
  for (const Term& term : terms_) {
    term.Gather(x, w);
    term.function->Jacobian(w, out, jacobian);
    for (const Term::Scatter& s : term.jacobian_scatter)
      values[s.slot] += s.coefficient * jacobian[s.source];
  }
}

void CollocationProblem::HessianValues(const double* x, double objective_factor,
                                       const double* multipliers, double* values) const {
  (void)objective_factor;  // the objective is linear
  std::fill(values, values + hessian_pattern_.size(), 0.0);
  double w[32], weights[32], hessian[32 * 32];
  for (const Term& term : terms_) {
    bool any = false;
    for (size_t o = 0; o < term.rows.size(); ++o) {
      weights[o] = 0.0;
      for (const auto& [row, scale] : term.rows[o]) weights[o] += scale * multipliers[row];
      any = any || weights[o] != 0.0;
    }
    if (!any) continue;
    term.Gather(x, w);
    term.function->Hessian(w, weights, hessian);
    for (const Term::Scatter& s : term.hessian_scatter)
      values[s.slot] += s.coefficient * hessian[s.source];
  }
}

void CollocationProblem::BuildSparsity() {
  std::map<std::pair<int, int>, int> jacobian_slots, hessian_slots;
  auto slot_of = [](std::map<std::pair<int, int>, int>& slots, nlp::SparsityPattern& pattern,
                    int row, int col) {
    auto [it, inserted] = slots.emplace(std::make_pair(row, col), pattern.size());
    if (inserted) {
      pattern.rows.push_back(row);
      pattern.cols.push_back(col);
    }
    return it->second;
  };
  linear_slots_.clear();
  for (const LinearEntry& e : linear_)
    linear_slots_.push_back(slot_of(jacobian_slots, jacobian_pattern_, e.row, e.variable));

  for (Term& term : terms_) {
    const int n = term.function->num_inputs();
    std::map<std::pair<int, int>, double> jacobian, hessian;  // (source, slot) -> coefficient
    for (const auto& [o, a] : term.function->jacobian_nonzeros())
      for (const auto& [row, scale] : term.rows[o])
        for (const auto& [variable, weight] : term.inputs[a])
          jacobian[{o * n + a, slot_of(jacobian_slots, jacobian_pattern_, row, variable)}] +=
              scale * weight;
    // The NLP Hessian block is A^T H A for the input map A; keep its lower triangle.
    for (const auto& [a, b] : term.function->hessian_nonzeros()) {
      for (const auto& [va, wa] : term.inputs[a]) {
        for (const auto& [vb, wb] : term.inputs[b]) {
          double coefficient = wa * wb;
          if (a == b) {
            if (va < vb) continue;  // (vb, va) is the same lower entry
          } else if (va == vb) {
            coefficient *= 2.0;  // H_ab and H_ba both land on the diagonal
          }
          const int row = std::max(va, vb), col = std::min(va, vb);
          hessian[{a * n + b, slot_of(hessian_slots, hessian_pattern_, row, col)}] += coefficient;
        }
      }
    }
    for (const auto& [key, coefficient] : jacobian)
      term.jacobian_scatter.push_back({key.first, key.second, coefficient});
    for (const auto& [key, coefficient] : hessian)
      term.hessian_scatter.push_back({key.first, key.second, coefficient});
  }
}

// ---------------------------------------------------------------------------------------------
void CollocationProblem::StateAt(const double* x, int interval, double tau, double* state) const {
  const std::vector<double> w = state_basis_.Values(tau);
  for (int i = 0; i < kNumSpatialStates; ++i) {
    state[i] = 0.0;
    for (int r = 0; r < state_basis_.size(); ++r)
      state[i] += w[r] * x[layout_.state(layout_.node(interval, r), i)];
  }
}

void CollocationProblem::StateSlopeAt(const double* x, int interval, double tau,
                                      double* ds_dx) const {
  const double h = grid_[interval + 1] - grid_[interval];
  const std::vector<double> w = state_basis_.Derivatives(tau);
  for (int i = 0; i < kNumSpatialStates; ++i) {
    ds_dx[i] = 0.0;
    for (int r = 0; r < state_basis_.size(); ++r)
      ds_dx[i] += w[r] / h * x[layout_.state(layout_.node(interval, r), i)];
  }
}

void CollocationProblem::InputsOf(const double* x, int interval, double* inputs) const {
  for (int i = 0; i < kNumInputs; ++i) inputs[i] = x[layout_.input(interval, i)];
}

void CollocationProblem::AuxAt(const double* x, int interval, double tau, double* aux) const {
  const std::vector<double> w = aux_basis_.Values(tau);
  for (int d = 0; d < kNumDrives; ++d) {
    aux[d] = 0.0;
    for (int m = 0; m < aux_basis_.size(); ++m) aux[d] += w[m] * x[layout_.aux(interval, d, m)];
  }
}

double CollocationProblem::FinalTime(const double* x) const {
  return x[layout_.state(layout_.num_nodes() - 1, model::kTime)];
}

double CollocationProblem::FinalEnergy(const double* x, int drive) const {
  const int component = drive == model::kTrolleyDrive ? model::kTrolleyEnergy : model::kHoistEnergy;
  return x[layout_.state(layout_.num_nodes() - 1, component)];
}

std::vector<TrajectoryPoint> CollocationProblem::Trajectory(const double* x) const {
  std::vector<TrajectoryPoint> points;
  auto add = [&](int k, double tau, bool is_end) {
    const double h = grid_[k + 1] - grid_[k];
    double s[kNumSpatialStates], u[kNumInputs], z[kNumDrives], power[kNumDrives];
    StateAt(x, k, tau, s);
    InputsOf(x, k, u);
    AuxAt(x, k, tau, z);
    model::SpatialPowers(s, u, power);
    TrajectoryPoint p;
    p.x_p = tau == 1.0 ? grid_[k + 1] : grid_[k] + h * tau;
    p.t = s[model::kTime];
    p.dx_p = s[model::kSpatialSpeed];
    p.y_p = s[model::kSpatialDepth];
    p.dy_p = s[model::kSpatialDepthRate];
    p.l = s[model::kSpatialRope];
    p.dl = s[model::kSpatialRopeRate];
    p.theta = s[model::kSpatialSway];
    p.dtheta = s[model::kSpatialSwayRate];
    p.E_T = s[model::kTrolleyEnergy];
    p.E_H = s[model::kHoistEnergy];
    p.F_T = u[model::kTrolleyForce];
    p.F_H = u[model::kHoistForce];
    p.P_T = power[model::kTrolleyDrive];
    p.P_H = power[model::kHoistDrive];
    p.z_T = z[model::kTrolleyDrive];
    p.z_H = z[model::kHoistDrive];
    p.stack_height = scenario_.StackHeightAt(p.x_p);
    p.clearance = scenario_.MaxDepthAt(p.x_p) - p.y_p;
    p.trolley_speed = model::SpatialTrolleySpeed(s);
    p.P_grid = model::SuppliedPower(p.P_T, scenario_.regeneration.trolley) +
               model::SuppliedPower(p.P_H, scenario_.regeneration.hoist);
    p.is_interval_end = is_end;
    p.interval = k;
    points.push_back(p);
  };
  for (int k = 0; k < layout_.intervals(); ++k) {
    add(k, 0.0, true);
    for (double tau : collocation_points_) add(k, tau, false);
  }
  add(layout_.intervals() - 1, 1.0, true);
  return points;
}

}  // namespace stsopt::transcription
