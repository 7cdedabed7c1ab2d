// The "verification" object of solution.json (its fields are documented in the README).
#pragma once

#include <nlohmann/json.hpp>

#include "stsopt/verify.h"

namespace stsopt::io {

// SI units throughout. What only the replay can tell (end errors, replay clearance, bound
// violations, replay energy, final time) is null when the solution could not be replayed,
// rather than zeros that would read as perfect.
nlohmann::ordered_json VerificationJson(const Verification& verification);

}  // namespace stsopt::io
