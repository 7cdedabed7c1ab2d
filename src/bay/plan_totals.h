// A plan's totals per alpha from its legs: shared by a run and by merging shards.
#pragma once

#include "stsopt/plan.h"

namespace stsopt::bay {

// Puts the legs in the files' order (by alpha, each alpha's legs kept in order), sorts the
// alphas and sums each alpha's legs into plan->totals.
void UpdatePlanTotals(BayPlan* plan);

}  // namespace stsopt::bay
