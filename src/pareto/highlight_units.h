// The energy unit of a sweep's texts (report, tradeoff.md): one for all its numbers.
#pragma once

#include "stsopt/pareto.h"
#include "util/human_units.h"

namespace stsopt::pareto {

// From the largest energy (total or of a drive) of the converged highlighted solutions.
util::Unit HighlightedEnergyUnit(const ParetoFront& front);

}  // namespace stsopt::pareto
