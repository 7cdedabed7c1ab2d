#include "transcription/resolution_bound.h"

#include "transcription/move_scale.h"

namespace stsopt::transcription {

bool HasAutomaticResolutionBound(const Scenario& scenario) {
  // Only with time phases at the rest points: the single spatial phase's end intervals start
  // from rest, so a bound there is infeasible on a coarse grid (the 40 t case at N 20, alpha
  // 0.1: 764 iterations to "infeasible", where unbounded it converges to a plan the
  // verification refuses as under-resolved, with the advice to add the block).
  return !scenario.discretization.max_interval_periods &&
         scenario.discretization.phases == kTimedEndsPhases && EnergyOutweighsTime(scenario);
}

std::optional<double> ResolutionBoundOf(const Scenario& scenario) {
  if (HasAutomaticResolutionBound(scenario)) return kAutomaticIntervalPeriods;
  return scenario.discretization.max_interval_periods;
}

Scenario WithResolutionBound(Scenario scenario) {
  scenario.discretization.max_interval_periods = ResolutionBoundOf(scenario);
  return scenario;
}

}  // namespace stsopt::transcription
