// The checks of Scenario::IsValid, one file for each part of a scenario (README, "Scenario
// files"). Each returns false with the field and the reason in *error. IsValid runs them in the
// order below: the later ones rely on what the earlier ones ensured (finite numbers, sorted
// stacks, a rope that can hang).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stsopt/scenario.h"

namespace stsopt::scenario_checks {

bool NumbersAreFinite(const Scenario& s, std::string* error);         // number_checks.cpp
bool ModelIsValid(const Scenario& s, std::string* error);             // model_checks.cpp
bool DiscretizationIsValid(const Scenario& s, std::string* error);    // discretization_checks.cpp
bool TravelAndStacksAreValid(const Scenario& s, std::string* error);  // stack_checks.cpp
bool LimitsAreValid(const Scenario& s, std::string* error);           // limit_checks.cpp
bool RestPointsAreValid(const Scenario& s, std::string* error);       // rest_point_checks.cpp
bool StacksLeaveAPassage(const Scenario& s, std::string* error);      // stack_checks.cpp

// The optional drive limits by their paths in a scenario file.
std::vector<std::pair<std::string, std::optional<double>>> DriveLimits(const Limits& limits);

inline std::string StackPath(size_t index) { return "stacks[" + std::to_string(index) + "]"; }

}  // namespace stsopt::scenario_checks
