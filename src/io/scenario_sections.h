// The blocks a scenario file and a bay file share (README, "Scenario files", "Bay plans"):
// `limits`, `discretization`, `objective` and a list of stacks, read strictly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/json_fields.h"
#include "stsopt/scenario.h"

namespace stsopt::io {

// An optional number that stays absent (std::nullopt) when the file does not give it.
bool ReadOptionalNumber(const Json& object, const std::string& path, const char* key,
                        std::optional<double>* number, std::string* error);

// The top-level `limits` (required): the force and rope ranges, the optional clearance and
// drive limits.
bool ReadLimits(const Json& root, Limits* limits, std::string* error);

// The top-level `discretization` (optional, and each of its fields): the fields left out take
// the defaults of its `phases`.
bool ReadDiscretization(const Json& root, Discretization* discretization, std::string* error);

// The top-level `objective` (optional, and each of its fields).
bool ReadObjective(const Json& root, ObjectiveScales* scales, std::string* error);

// The top-level array `key` (required) of {from, to, height}.
bool ReadStacks(const Json& root, const char* key, std::vector<Stack>* stacks,
                std::string* error);

}  // namespace stsopt::io
