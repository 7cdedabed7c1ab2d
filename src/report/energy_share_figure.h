// The stacked bar of where each highlighted solution's grid energy goes (EnergySharesOf), one
// bar per solution: positive parts stacked up from 0, negative ones (a motion that gives energy
// back) down from 0, the grid's total marked on each bar.
#pragma once

#include <string>
#include <vector>

#include "stsopt/solve.h"

namespace stsopt::report {

// The gnuplot body; one datablock $share<i> per part (rows: bar x, middle, x from, x to,
// bottom, top, and the part's energy in the figure's unit) and $total (x, total).
std::string EnergyShareScript(const std::vector<const Solution*>& solutions);

}  // namespace stsopt::report
