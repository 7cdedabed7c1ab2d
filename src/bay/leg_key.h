// The journal's key of a leg (include/stsopt/leg_journal.h): what decides its result.
#pragma once

#include <string>

#include "stsopt/plan.h"
#include "stsopt/scenario.h"

namespace stsopt::bay {

// Bumped when a journalled outcome's meaning or its fields change.
inline constexpr int kLegJournalFormat = 1;

// SHA-256 of the canonical JSON of: the journal format and stsopt's version, the leg's scenario
// at its alpha (ScenarioToJson: crane, limits, stacks, discretization, objective scales, ...),
// the solve options that shape the solution (backend, iteration limit, tolerances, IPOPT's own
// options) and whether it is verified. Not the time limit: a limit only stops a solve, and a
// stopped one is not journalled (Journalled). Not jobs, progress or print level.
std::string LegKey(const Scenario& scenario_at_alpha, const PlanOptions& options);

}  // namespace stsopt::bay
