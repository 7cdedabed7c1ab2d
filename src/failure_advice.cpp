#include "failure_advice.h"

#include <cmath>
#include <string>
#include <vector>

#include "stsopt/objective_advice.h"
#include "transcription/resolution_bound.h"
#include "util/format.h"

namespace stsopt {
namespace {

// The narrowest free band between limits.min_depth and the clearance above a stack, and the
// stack (-1: none); the rail height when there is no stack.
double NarrowestCorridor(const Scenario& scenario, int* stack) {
  double narrowest = scenario.rail_height - scenario.limits.min_depth;
  *stack = -1;
  for (size_t i = 0; i < scenario.stacks.size(); ++i) {
    const double band = scenario.SafeDepthOver(scenario.stacks[i].height) - scenario.limits.min_depth;
    if (band < narrowest) narrowest = band, *stack = static_cast<int>(i);
  }
  return narrowest;
}

}  // namespace

std::string FailureAdvice(const Scenario& scenario, SolveStatus status, bool warm) {
  if (status == SolveStatus::kConverged || status == SolveStatus::kInvalidInput) return "";
  std::vector<std::string> advice;
  if (scenario.discretization.phases == kSpatialPhases) {
    advice.push_back("likely cause: the spatial phase starts and ends at rest, where dx_p = 0, "
                     "which the optimizer finds hardest beside a steep lift or lowering; try the "
                     "default \"phases\": \"timed_ends\" (--phases timed_ends)");
  }
  if (!ObjectiveScaleWarning(scenario, "").empty()) {
    advice.push_back("likely cause: no `objective` block at crane scale, so a second weighs as "
                     "much as a joule and the optimum is a very slow move; add " +
                     ObjectiveBlockFor(scenario) +
                     (transcription::ResolutionBoundOf(scenario)
                          ? std::string()
                          : std::string(", or keep the weights and bound the intervals to half "
                                        "a sway period (--max-interval-periods 0.5)")));
  }
  if (status == SolveStatus::kInfeasible) {
    int stack = -1;
    const double corridor = NarrowestCorridor(scenario, &stack);
    const double g = scenario.crane.gravity;
    advice.push_back(util::Format(
        "likely cause: limits that leave no motion: the narrowest corridor is %.3g m deep "
        "(%s, between limits.min_depth and limits.clearance), and limits.sway_angle %.3g rad "
        "lets the payload accelerate sideways by at most g tan(sway) = %.3g m/s^2; try a "
        "smaller limits.clearance, a larger limits.sway_angle, or more intervals",
        corridor, stack >= 0 ? ("over stacks[" + std::to_string(stack) + "]").c_str()
                             : "no stacks",
        scenario.limits.sway_angle, g * std::tan(scenario.limits.sway_angle)));
  }
  if (advice.empty() && warm) {
    advice.push_back("likely cause: the warm start, a neighbour's solution, is far from this "
                     "optimum; try a cold start (stsopt solve)");
  } else if (advice.empty()) {
    advice.push_back("likely cause: a cold start far from the optimum; try --ipopt-option "
                     "bound_mult_init_method=constant, more intervals (--intervals), or a "
                     "nearby alpha first (stsopt pareto warm-starts each from its neighbour)");
  }
  std::string joined;
  for (const std::string& line : advice) joined += (joined.empty() ? "" : "; ") + line;
  return joined;
}

}  // namespace stsopt
