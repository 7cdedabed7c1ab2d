// The initial guess around the vertical phases (start.lift, end.lower): the horizontal move's
// guess is made between the top of the lift and the start of the lowering, shifted by the
// lift's time and energy, and the vertical phases get a smooth straight rise or descent.
#pragma once

#include <vector>

#include "stsopt/scenario.h"
#include "transcription/characteristic_scales.h"
#include "transcription/time_stages.h"
#include "transcription/variable_layout.h"

namespace stsopt::transcription {

// The move without its vertical travel: from the top of the lift to the start of the lowering.
Scenario HorizontalMove(const Scenario& scenario);

// [m/s] the hoist speed a vertical phase's guess uses: half the hoist's limit, else the move's
// typical speed.
double GuessedHoistSpeed(const Scenario& scenario, const CharacteristicScales& units);

// Time and energies where a phase of the guess ends (0 before the move).
struct GuessEnd {
  double time = 0.0, trolley_energy = 0.0, hoist_energy = 0.0;
};

// A vertical phase's guess into x, from `before` (the move's start, or C's end): depth and rope
// along d0 + D (s - sin(2 pi s) / (2 pi)), s = t / T, at rest at both ends, T from the hoist
// speed; the hoist force that carries it, F_T = 0. Returns where it ends.
GuessEnd SetVerticalGuess(const Scenario& scenario, const TimeStages& stages, double hoist_speed,
                          const GuessEnd& before, std::vector<double>* x);

// Where the guess in x ends on `layout`: its last node's time and energies.
GuessEnd GuessEndOf(const VariableLayout& layout, const std::vector<double>& x);

// Adds `by`'s time and energies to every node of `layout` in x.
void ShiftGuess(const VariableLayout& layout, const GuessEnd& by, std::vector<double>* x);

}  // namespace stsopt::transcription
