// The scenario's `regeneration` and `drives` blocks (README, "Scenario files"): read strictly,
// and written back so that the file reads as the same scenario.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "io/json_fields.h"
#include "stsopt/scenario.h"

namespace stsopt::io {

// Both optional. drives.<drive>.regeneration_efficiency is the long form of
// regeneration.<drive> (with motoring_efficiency 1 the paper's gamma): giving both is an error.
bool ReadRegenerationAndDrives(const Json& root, Scenario* scenario, std::string* error);

// The `drives` block: speed_loop_bandwidth always (as before), the drive model when it is not
// the neutral default, so that files of the paper's model stay as they were.
nlohmann::ordered_json DrivesToJson(const Drives& drives);

}  // namespace stsopt::io
