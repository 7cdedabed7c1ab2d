#include "list_arguments.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace stsopt::cli {
namespace {

bool ParseNumber(const std::string& option, const std::string& text, double* value,
                 std::string* error) {
  const char* begin = text.c_str();
  char* end = nullptr;
  *value = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(*value)) {
    *error = option + ": '" + text + "' is not a number";
    return false;
  }
  return true;
}

// The decimal nearest to `value` at 12 significant digits: a range's 0.01 + 6 * 0.01 is then
// the same double as a typed 0.07.
double Tidy(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", value);
  return std::strtod(buffer, nullptr);
}

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t begin = 0;
  for (size_t end; (end = text.find(separator, begin)) != std::string::npos; begin = end + 1)
    parts.push_back(text.substr(begin, end - begin));
  parts.push_back(text.substr(begin));
  return parts;
}

}  // namespace

bool ParseAlphaList(const std::string& option, const std::string& text,
                    std::vector<double>* alphas, std::string* error) {
  alphas->clear();
  if (text.empty()) {
    *error = option + ": the list is empty";
    return false;
  }
  if (text.find(':') != std::string::npos) {
    const std::vector<std::string> parts = Split(text, ':');
    if (parts.size() != 3) {
      *error = option + ": a range is start:step:stop, got '" + text + "'";
      return false;
    }
    double start, step, stop;
    if (!ParseNumber(option, parts[0], &start, error) ||
        !ParseNumber(option, parts[1], &step, error) || !ParseNumber(option, parts[2], &stop, error))
      return false;
    if (!(step > 0)) {
      *error = option + ": the step of '" + text + "' must be > 0";
      return false;
    }
    if (stop < start) {
      *error = option + ": the range '" + text + "' ends before it starts";
      return false;
    }
    const double count = std::floor((stop - start) / step + 1e-9) + 1;
    if (count > 100000) {
      *error = option + ": the range '" + text + "' has more than 100000 alphas";
      return false;
    }
    for (int k = 0; k < static_cast<int>(count); ++k) alphas->push_back(Tidy(start + k * step));
    return true;
  }
  for (const std::string& part : Split(text, ',')) {
    double alpha;
    if (part.empty()) {
      *error = option + ": an empty entry in '" + text + "'";
      return false;
    }
    if (!ParseNumber(option, part, &alpha, error)) return false;
    alphas->push_back(alpha);
  }
  return true;
}

bool ParseIntegerList(const std::string& option, const std::string& text,
                      std::vector<int>* values, std::string* error) {
  std::vector<std::string> names;
  if (!ParseNameList(option, text, &names, error)) return false;
  values->clear();
  for (const std::string& name : names) {
    char* end = nullptr;
    const long value = std::strtol(name.c_str(), &end, 10);
    if (end != name.c_str() + name.size() || value < -1000000 || value > 1000000) {
      *error = option + ": '" + name + "' is not an integer";
      return false;
    }
    values->push_back(static_cast<int>(value));
  }
  return true;
}

bool ParseNameList(const std::string& option, const std::string& text,
                   std::vector<std::string>* names, std::string* error) {
  if (text.empty()) {
    *error = option + ": the list is empty";
    return false;
  }
  *names = Split(text, ',');
  for (const std::string& name : *names) {
    if (name.empty()) {
      *error = option + ": an empty entry in '" + text + "'";
      return false;
    }
  }
  return true;
}

}  // namespace stsopt::cli
