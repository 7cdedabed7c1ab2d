#include "transcription/phase_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "transcription/grid.h"
#include "transcription/grid_obstacles.h"

namespace stsopt::transcription {
namespace {

// The highest stack anywhere on the closed window [from, to], its ends included.
double HighestStackOn(const Scenario& scenario, double from, double to) {
  return std::max({HighestStackWithin(scenario, from, to), scenario.StackHeightAt(from),
                   scenario.StackHeightAt(to)});
}

// `name` is "start" or "end"; the depth is where the horizontal move begins or ends (below a
// lift's top, a lowering's start). The phase holds its payload limits.clearance above the highest
// stack in its window, so a move that begins deeper than that would have to jump up or cut the
// stack: IPOPT then toils for hundreds of iterations to call it infeasible (a rest point level
// with equal neighbours, clearance 0.5 m: 721 iterations). Exactly at that depth is fine (a lift
// sized to the clearance); rounding aside, hence the 1e-9 of the rail height.
std::string WindowConflict(const Scenario& scenario, const char* name, const RestPoint& point,
                           const TimeWindow& window, double height, int intervals) {
  const double safe = scenario.SafeDepthOver(height);
  if (point.MoveDepth() <= safe + 1e-9 * scenario.rail_height) return "";
  const bool start = std::string(name) == "start";
  const double clearance = height > 0.0 ? scenario.limits.clearance : 0.0;
  char above[160] = "";
  if (clearance > 0.0)
    std::snprintf(above, sizeof(above), " less limits.clearance %.6g (depth %.6g)", clearance,
                  safe);
  char message[800];
  if (point.vertical_travel > 0.0) {
    std::snprintf(message, sizeof(message),
                  "%s: the %s at depth %.6g, below the top of a stack (height %.6g, "
                  "under the container's footprint where it has one)%s in the x-window "
                  "[%.6g, %.6g] of its time phase, so the box would cut that stack; %s at "
                  "least %.6g m, or use more intervals",
                  start ? "start.lift" : "end.lower",
                  start ? "lift ends the vertical rise" : "lowering starts its vertical descent",
                  point.MoveDepth(), height, above, window.from, window.to,
                  start ? "lift" : "lower", point.depth - safe);
    return message;
  }
  std::snprintf(message, sizeof(message),
                "discretization: the %s depth %.6g is below the top of a stack (height %.6g)%s "
                "in the x-window [%.6g, %.6g] of its time phase (the grid's %d end intervals), "
                "so the phase's one depth bound would cut that stack; use more intervals, "
                "\"phases\": \"spatial\", or %s %.6g m or more",
                name, point.depth, height, above, window.from, window.to, intervals,
                start ? "a start.lift of" : "an end.lower of", point.depth - safe);
  return message;
}

// The vertical phase at a rest point: the trolley still over it, the payload no deeper than
// the rest depth.
TimeWindow VerticalWindow(const RestPoint& point) {
  return {point.x, point.x, point.depth, /*trolley_held=*/true};
}

}  // namespace

namespace {
double PlanMargin(const Scenario& scenario) {
  if (scenario.discretization.phases != kTimedEndsPhases) return 0.0;
  return kPlanMarginShare *
         std::max(std::abs(scenario.end.x - scenario.start.x), scenario.rail_height);
}
}  // namespace

double PlanSafeDepthOver(const Scenario& scenario, double stack_height) {
  return scenario.SafeDepthOver(stack_height) - (stack_height > 0.0 ? PlanMargin(scenario) : 0.0);
}

Limits PlanLimits(const Scenario& scenario) {
  Limits limits = scenario.limits;
  limits.min_depth += PlanMargin(scenario);
  return limits;
}

namespace {
// The deepest a time phase's horizontal move may begin or end at: limits.clearance above the
// highest stack in its window, with the window's slack.
double WindowSafeDepth(const Scenario& scenario, const TimeWindow& window) {
  const double slack = kWindowSlack * (window.to - window.from);
  return scenario.SafeDepthOver(HighestStackOn(scenario, window.from - slack, window.to + slack));
}
}  // namespace

PhasePlan PlanPhases(const Scenario& scenario) {
  PhasePlan plan;
  std::vector<double> grid = GridOf(scenario);
  plan.timed_ends = scenario.discretization.phases == kTimedEndsPhases;
  if (!plan.timed_ends) {
    plan.spatial_grid = std::move(grid);
    return plan;
  }
  const int n = static_cast<int>(grid.size()) - 1;
  const double length = grid[n] - grid[0];
  // Symmetric: the graded grid is, and the uniform one too.
  int m = 1;
  while (m < (n - 2) / 2 && grid[m] - grid[0] < kEndShare * length * (1.0 - 1e-12)) ++m;
  plan.spatial_grid.assign(grid.begin() + m, grid.end() - m);
  plan.lift_off = {grid[0], grid[m], 0.0};
  plan.set_down = {grid[n - m], grid[n], 0.0};
  for (auto [window, point, name] :
       {std::make_tuple(&plan.lift_off, &scenario.start, "start"),
        std::make_tuple(&plan.set_down, &scenario.end, "end")}) {
    const double slack = kWindowSlack * (window->to - window->from);
    const double height = HighestStackOn(scenario, window->from - slack, window->to + slack);
    window->max_depth = PlanSafeDepthOver(scenario, height);
    if (plan.conflict.empty())
      plan.conflict = WindowConflict(scenario, name, *point, *window, height, m);
  }
  plan.hoist_lift = scenario.start.vertical_travel > 0.0;
  plan.hoist_lower = scenario.end.vertical_travel > 0.0;
  plan.lift = VerticalWindow(scenario.start);
  plan.lower = VerticalWindow(scenario.end);
  return plan;
}

VerticalTravel LeastVerticalTravel(const Scenario& scenario) {
  const PhasePlan plan = PlanPhases(scenario);
  if (!plan.timed_ends) return {};
  return {std::max(0.0, scenario.start.depth - WindowSafeDepth(scenario, plan.lift_off)),
          std::max(0.0, scenario.end.depth - WindowSafeDepth(scenario, plan.set_down))};
}

}  // namespace stsopt::transcription
