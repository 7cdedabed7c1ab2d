#include "validation_messages.h"

#include "util/format.h"

namespace stsopt::validation {

std::string FormatNumber(double value) { return util::ExactNumber(value); }

std::string ComputedNumber(double value, double compared_with) {
  const std::string short_text = util::Format("%.10g", value);
  const bool reads_alike = short_text == util::Format("%.10g", compared_with);
  return reads_alike && value != compared_with ? util::ExactNumber(value) : short_text;
}

std::string ComputedNumber(double value) { return util::Format("%.10g", value); }

bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

std::string Got(double value) { return " (got " + FormatNumber(value) + ")"; }

}  // namespace stsopt::validation
