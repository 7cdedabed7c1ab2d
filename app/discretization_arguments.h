// The discretization overrides every solving command takes: --phases, --intervals, --degree,
// --time-intervals, --aux-degree, --grid, --grading, --max-interval-periods.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "stsopt/scenario.h"

namespace stsopt::cli {

struct DiscretizationArguments {
  std::optional<int> intervals, degree, aux_degree, time_intervals;
  std::optional<std::string> grid, phases;
  std::optional<double> grading, max_interval_periods;

  // Declares the options on `command`, bound to this.
  void AddTo(CLI::App* command);
  // Overrides the scenario's discretization with what was given; then checks the scenario.
  bool ApplyTo(Scenario* scenario, std::string* error) const;
};

}  // namespace stsopt::cli
