// printf-style formatting into a std::string, for reports and messages.
#pragma once

#include <string>

namespace stsopt::util {

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace stsopt::util
