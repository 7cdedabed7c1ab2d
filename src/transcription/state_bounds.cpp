#include "transcription/state_bounds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "transcription/phase_plan.h"

namespace stsopt::transcription {
namespace {

using model::kNumSpatialStates;
constexpr double kInf = std::numeric_limits<double>::infinity();

double NodeMaxDepth(const Scenario& scenario, const SpatialStages& stages,
                    const GridObstacles& obstacles, int interval, int r) {
  // Grid points clear the stacks on both sides of them, points inside an interval the stacks
  // in it (see grid_obstacles.h).
  if (r == 0) return PlanSafeDepthOver(scenario, obstacles.around_point[interval]);
  if (r == stages.state_basis().size() - 1)
    return PlanSafeDepthOver(scenario, obstacles.around_point[interval + 1]);
  return PlanSafeDepthOver(scenario, obstacles.within_interval[interval]);
}

}  // namespace

void StateBounds(const Limits& limits, double max_depth, int component, double* lower,
                 double* upper) {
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

void ImpliedRange(const LinearCombination& c, const std::vector<double>& lower,
                  const std::vector<double>& upper, double* implied_lo, double* implied_hi) {
  *implied_lo = *implied_hi = 0.0;
  for (const auto& [variable, weight] : c) {
    const double a = weight * lower[variable], b = weight * upper[variable];
    *implied_lo += std::isnan(a) ? -kInf : std::min(a, b);
    *implied_hi += std::isnan(b) ? kInf : std::max(a, b);
  }
}

void SetNodeBounds(const Scenario& scenario, const SpatialStages& stages,
                   const GridObstacles& obstacles, std::vector<double>* lower_bounds,
                   std::vector<double>* upper_bounds) {
  const VariableLayout& layout = stages.layout();
  std::vector<double>& lower = *lower_bounds;
  std::vector<double>& upper = *upper_bounds;
  const Limits limits = PlanLimits(scenario);
  for (int k = 0; k < layout.intervals(); ++k) {
    lower[layout.input(k, model::kTrolleyForce)] = limits.trolley_force.min;
    upper[layout.input(k, model::kTrolleyForce)] = limits.trolley_force.max;
    lower[layout.input(k, model::kHoistForce)] = limits.hoist_force.min;
    upper[layout.input(k, model::kHoistForce)] = limits.hoist_force.max;
  }
  for (int k = 0; k < layout.intervals(); ++k) {
    for (int r = (k == 0 ? 0 : 1); r < stages.state_basis().size(); ++r) {
      const double max_depth = NodeMaxDepth(scenario, stages, obstacles, k, r);
      const int node = layout.node(k, r);
      for (int i = 0; i < kNumSpatialStates; ++i)
        StateBounds(limits, max_depth, i, &lower[layout.state(node, i)],
                    &upper[layout.state(node, i)]);
    }
  }
}

double InterpolatedBoundRows::InterpolatedMaxDepth(int interval, double tau) const {
  // The moving payload keeps limits.clearance, the rest points need not (see Limits). Next to a
  // rest point the interpolated state leans on the fixed rest node with weight w, so the margin
  // is asked for only in the share 1 - w (w clipped to [0, 1]) the moving nodes carry: a rest
  // point on the stack top and moving nodes at h - s - clearance always meet it. The full margin
  // would force the d = 1 midpoint's other node down to h - s - 2 clearance.
  const LagrangeBasis& basis = stages_.state_basis();
  const double height = obstacles_.within_interval[interval];
  double share = 1.0;
  int rest_node = -1;
  if (stages_.ends_at_rest() && interval == 0) rest_node = 0;
  if (stages_.ends_at_rest() && interval == stages_.intervals() - 1) rest_node = basis.size() - 1;
  if (rest_node >= 0) share = 1.0 - std::clamp(basis.Values(tau)[rest_node], 0.0, 1.0);
  // The whole margin: limits.clearance and the timed ends' plan margin over a stack, 0 over ground.
  const double margin = scenario_.rail_height - height - PlanSafeDepthOver(scenario_, height);
  return scenario_.rail_height - height - share * margin;
}

void InterpolatedBoundRows::AddRows(int interval, double tau, TermAssembly* rows) {
  static const char* const kStateNames[kNumSpatialStates] = {
      "t", "dx_p", "y_p", "dy_p", "l", "dl", "theta", "dtheta", "E_T", "E_H"};
  const std::vector<double>& lower = variable_lower_;
  const std::vector<double>& upper = variable_upper_;
  const std::vector<double>& grid = stages_.grid();
  const double max_depth = InterpolatedMaxDepth(interval, tau);
  const Limits limits = PlanLimits(scenario_);
  for (int i = 0; i < kNumSpatialStates; ++i) {
    double lo, hi;
    StateBounds(limits, max_depth, i, &lo, &hi);
    if (lo == -kInf && hi == kInf) continue;
    // What the nodes' own bounds allow at tau: the row is implied when that lies within it,
    // and can never be met when the two do not meet (this row is the only one on the state's
    // value in the interval, so that check is exact).
    const LinearCombination c = stages_.StateCombination(interval, tau, i);
    double implied_lo, implied_hi;
    ImpliedRange(c, lower, upper, &implied_lo, &implied_hi);
    if (implied_lo >= lo && implied_hi <= hi) continue;
    if ((implied_hi < lo || implied_lo > hi) && conflict_->empty()) {
      char message[500];
      std::snprintf(message, sizeof(message),
                    "discretization: in the grid interval [%.6g, %.6g] %s at the last "
                    "collocation point must lie in [%.6g, %.6g], but its node bounds only allow "
                    "[%.6g, %.6g] there (degree %d); use another degree or grid, or leave more "
                    "room between limits.min_depth and the stack tops less limits.clearance",
                    grid[interval], grid[interval + 1], kStateNames[i], lo, hi, implied_lo,
                    implied_hi, stages_.layout().degree());
      *conflict_ = message;
    }
    rows->AddLinear(rows->AddRow(lo, hi, units_.State(i)), c, 1.0);
  }
}

}  // namespace stsopt::transcription
