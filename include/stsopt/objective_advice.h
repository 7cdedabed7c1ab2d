// Whether a scenario's objective weighs time against energy the way its user likely means.
// Without an `objective` block J = alpha t_f [s] + (1 - alpha) E [J]: at lab scale a second and
// a joule are of a size, at crane scale a move is tens of seconds and megajoules, so energy
// rules at any alpha short of 1, and the optimum is a slow move of minutes that the collocation
// no longer resolves (README, "A meaningful alpha").
#pragma once

#include <string>
#include <vector>

#include "stsopt/scenario.h"

namespace stsopt {

// A move's own time and energy, the sizes an `objective` block would give them.
struct CharacteristicObjective {
  double time = 0.0;             // [s] the initial guess's transfer time
  double vertical_travel = 0.0;  // [m] up over the highest stack on the way, and down to the end
  // [J] the payload's weight times vertical_travel: what the hoist moves, drawn or given back;
  // where the move need not hoist, the kinetic scale (m1 + m2) (travel / time)^2.
  double energy = 0.0;
  double energy_per_time() const { return time > 0.0 ? energy / time : 0.0; }
};

CharacteristicObjective CharacteristicObjectiveOf(const Scenario& scenario);

// `"objective": {"time_scale": T, "energy_scale": E}` with the move's own T and E, rounded to
// two digits as a person would write them into the scenario.
std::string ObjectiveBlockFor(const Scenario& scenario);

// The warning applies when the energy per time is this many times larger or smaller than
// 1 J/s. The paper: 0.35 J/s (1.18 J over 3.3 s); the 40 t move: 5.2e5 J/s (9.8 MJ
// over 19 s).
constexpr double kObjectiveScaleMismatch = 100.0;

// Lines to print before solving (without a prefix), empty when the scenario has its own
// objective scales or the defaults suit it. `scenario_argument` is how the user named the
// scenario on the command line, for the `stsopt alpha` command it suggests.
std::vector<std::string> ObjectiveScaleWarning(const Scenario& scenario,
                                               const std::string& scenario_argument);

}  // namespace stsopt
