// How Scenario::IsValid and its checks (src/scenario/) and the bay's word a refusal: one
// spelling of the numbers for every field.
#pragma once

#include <string>

namespace stsopt::validation {

// Shortest spelling that reads back as the same double, so that a message never shows two
// different numbers as equal (0.30000000000000004 vs 0.3).
std::string FormatNumber(double value);
// A number the check computed (a difference, a weight), not one the user typed: 10 digits, so
// 45 - 2.591 reads 42.409, not its exact binary spelling 42.409000000000006.
// Beside the number it is compared with, it keeps every digit when 10 would spell the two alike
// (a box resting exactly on a stack top, 40 - 32.137, against a typed 7.863).
std::string ComputedNumber(double value, double compared_with);
std::string ComputedNumber(double value);

// Sets *error (when given) and returns false.
bool Fail(std::string* error, const std::string& message);
// " (got <value>)", the value as typed (FormatNumber).
std::string Got(double value);

}  // namespace stsopt::validation
