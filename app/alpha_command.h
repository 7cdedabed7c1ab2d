// `stsopt alpha SCENARIO --time-price P --energy-price Q`: the alpha at which the objective is
// proportional to money, for the scenario's objective scales.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace stsopt::cli {

struct AlphaArguments {
  std::string scenario;
  double time_price = 0.0;    // per hour of crane time
  double energy_price = 0.0;  // per kWh
};

CLI::App* AddAlphaCommand(CLI::App* app, AlphaArguments* args);

int RunAlpha(const AlphaArguments& args);

}  // namespace stsopt::cli
