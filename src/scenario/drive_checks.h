// The checks of Scenario::IsValid for the drive model (drives.trolley, drives.hoist,
// drives.auxiliary_power, objective.peak_weight), kept beside scenario.cpp.
#pragma once

#include <string>

#include "stsopt/scenario.h"

namespace stsopt {

// False with the field and the reason in *error.
bool DriveModelIsValid(const Scenario& scenario, std::string* error);
// limits.grid_power (already > 0) above what the crane draws standing still.
bool GridPowerLeavesAMove(const Scenario& scenario, std::string* error);

}  // namespace stsopt
