// Where a solution's grid energy goes, part by part, for the summaries and the stacked-bar
// figure: the parts add up to Solution::energy_total() exactly.
#pragma once

#include <string>
#include <vector>

#include "stsopt/solve.h"

namespace stsopt::report {

struct EnergyShare {
  std::string name;  // for a legend
  double energy = 0.0;  // [J]
};

// In order: auxiliaries, copper, friction, conversion (the drives' efficiencies), the store's
// round-trip loss and the energy left in it (final less initial charge), and the motion: the
// rest, the change of the crane's and drives' mechanical energy to the plan's accuracy (the
// epigraph's slack included). Parts below kVisibleShare of the largest (0 for this solution's
// model, or a store idle to the solver's tolerance) join the motion; the motion is always there.
inline constexpr double kVisibleShare = 1e-6;

std::vector<EnergyShare> EnergySharesOf(const Solution& solution);

}  // namespace stsopt::report
