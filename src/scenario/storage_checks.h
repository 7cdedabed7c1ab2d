// The check of Scenario::IsValid for drives.storage (the DC-bus store), beside scenario.cpp.
#pragma once

#include <string>

#include "stsopt/scenario.h"

namespace stsopt {

// True without a store; false with the field and the reason in *error.
bool StorageIsValid(const Scenario& scenario, std::string* error);

}  // namespace stsopt
