// What a warm start may carry, for every optimizer alike (IPOPT and stage-ipm).
#pragma once

#include <cstddef>
#include <string>

#include "stsopt/solve.h"

namespace stsopt::nlp {

// Whether any multiplier array is given.
bool HasMultipliers(const NlpIterate& iterate);

// A warm start has all three multiplier arrays of the problem's sizes (a primal-dual start)
// or none (a primal-only start); anything else is refused with the array named in `error`.
bool CheckWarmStartMultipliers(const NlpIterate& warm_start, size_t n, size_t m,
                               std::string* error);

}  // namespace stsopt::nlp
