#include "transcription/move_scale.h"

#include <algorithm>
#include <cmath>

#include "transcription/characteristic_scales.h"
#include "transcription/initial_guess.h"
#include "transcription/solver_frame.h"

namespace stsopt::transcription {

CharacteristicObjective MoveTimeAndEnergyOf(const Scenario& scenario) {
  CharacteristicObjective c;
  const SolverFrame frame(scenario);  // the guess is built for a move in +x
  c.time = EstimatedTransferTime(frame.scenario());
  // The highest stack under the container's footprint on the way, and the depth over it.
  const double from = std::min(scenario.start.x, scenario.end.x);
  const double to = std::max(scenario.start.x, scenario.end.x);
  double highest = 0.0;
  for (const Stack& stack : scenario.FootprintStacks())
    if (stack.to > from && stack.from < to) highest = std::max(highest, stack.height);
  const double over = scenario.SafeDepthOver(highest);
  c.vertical_travel = std::max(0.0, scenario.start.depth - over) +
                      std::max(0.0, scenario.end.depth - over);
  if (c.vertical_travel == 0.0)
    c.vertical_travel = std::fabs(scenario.end.depth - scenario.start.depth);
  const CraneParameters& crane = scenario.crane;
  if (c.vertical_travel > 0.0) {
    c.energy = crane.payload_mass * crane.gravity * c.vertical_travel;
  } else {
    c.energy = CharacteristicScalesOf(frame.scenario(), c.time).energy;
  }
  return c;
}

RulingTerm RulingTermOf(const Scenario& scenario) {
  const ObjectiveScales defaults;
  if (scenario.objective.time_scale != defaults.time_scale ||
      scenario.objective.energy_scale != defaults.energy_scale)
    return RulingTerm::kNeither;
  const double ratio = MoveTimeAndEnergyOf(scenario).energy_per_time();  // J/s
  if (ratio > kObjectiveScaleMismatch) return RulingTerm::kEnergy;
  if (ratio > 0.0 && ratio < 1.0 / kObjectiveScaleMismatch) return RulingTerm::kTime;
  return RulingTerm::kNeither;
}

bool EnergyOutweighsTime(const Scenario& scenario) {
  return RulingTermOf(scenario) == RulingTerm::kEnergy;
}

}  // namespace stsopt::transcription
