#include <cmath>
#include <cstdio>
#include <string>

#include "solver/ipopt_solver.h"
#include "stsopt/solve.h"

namespace stsopt {

namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

}  // namespace

bool SolveOptions::IsValid(std::string* error) const {
  if (max_iterations < 1) {
    return Fail(error, "max_iterations: must be >= 1 (got " + std::to_string(max_iterations) + ")");
  }
  if (!std::isfinite(tolerance) || !(tolerance > 0)) {
    return Fail(error, "tolerance: must be a finite number > 0 (got " + FormatNumber(tolerance) +
                           ")");
  }
  if (!std::isfinite(complementarity_tolerance) || !(complementarity_tolerance > 0)) {
    return Fail(error, "complementarity_tolerance: must be a finite number > 0 (got " +
                           FormatNumber(complementarity_tolerance) + ")");
  }
  if (!std::isfinite(time_limit) || time_limit < 0) {
    return Fail(error, "time_limit: must be a finite number >= 0 [s] (0: none; got " +
                           FormatNumber(time_limit) + ")");
  }
  if (!std::isfinite(memory_limit) || memory_limit < 0) {
    return Fail(error, "memory_limit: must be a finite number >= 0 [bytes] (0: the memory "
                       "available; got " + FormatNumber(memory_limit) + ")");
  }
  // IPOPT's own range for print_level.
  if (print_level < 0 || print_level > 12) {
    return Fail(error, "print_level: must be in 0..12 (got " + std::to_string(print_level) + ")");
  }
  for (const auto& [name, value] : ipopt_options) {
    if (name.empty()) return Fail(error, "ipopt_options: an option name is empty");
    // An empty value would reach IPOPT as an empty string option, which it rejects obscurely.
    if (value.empty()) return Fail(error, "ipopt_options." + name + ": the value is empty");
  }
  // Names and value types are IPOPT's to judge: ask it before any solve starts.
  std::string ipopt_error;
  if (!solver::ValidateIpoptOptions(ipopt_options, &ipopt_error)) return Fail(error, ipopt_error);
  return true;
}

}  // namespace stsopt
