// printf-style formatting into a std::string, for reports and messages.
#pragma once

#include <string>

namespace stsopt::util {

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

// The shortest decimal that reads back as the same double: 0.07, not %.17g's
// 0.070000000000000007, and never two different doubles spelled alike. For files and messages.
std::string ExactNumber(double value);

}  // namespace stsopt::util
