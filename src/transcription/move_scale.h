// A move's own time and energy (the sizes an `objective` block would give them) and how the
// default objective (1 s against 1 J) weighs one against the other: the one place that says
// whether energy or time rules a scenario without the block, for the warning before solving
// (stsopt/objective_advice.h) and the automatic resolution bound (resolution_bound.h).
#pragma once

#include "stsopt/objective_advice.h"
#include "stsopt/scenario.h"

namespace stsopt::transcription {

// The fast guess's transfer time, and what the hoist lifts and lowers (or, where it need not,
// the kinetic scale) as the energy (stsopt::CharacteristicObjectiveOf).
CharacteristicObjective MoveTimeAndEnergyOf(const Scenario& scenario);

// Which term the default objective lets rule: none where the scenario has its own
// `objective` block or the move's energy per time is within kObjectiveScaleMismatch of 1 J/s.
enum class RulingTerm { kNeither, kEnergy, kTime };
RulingTerm RulingTermOf(const Scenario& scenario);

// RulingTermOf(scenario) == RulingTerm::kEnergy: energy outweighs time at every alpha short of 1.
bool EnergyOutweighsTime(const Scenario& scenario);

}  // namespace stsopt::transcription
