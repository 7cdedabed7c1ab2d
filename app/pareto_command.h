// `stsopt pareto`: sweeps alpha, writes the front, the trade-offs and the figures.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "clearance_argument.h"
#include "discretization_arguments.h"
#include "figure_arguments.h"

namespace stsopt::cli {

struct ParetoArguments {
  std::string scenario = "paper";
  std::string alphas = "0.01:0.01:0.99";
  std::optional<std::string> highlight;  // default: DefaultHighlights of the alphas
  std::optional<int> jobs;  // default: the number of cores
  std::string out;
  std::string backend;
  double time_limit = 0.0;  // [s] per solve, 0: none
  DiscretizationArguments discretization;
  ClearanceArgument clearance;
  int chain_length = 25;
  bool cold = false;
  FigureArguments figures;
  bool no_verify = false;
  bool no_report = false;  // skip DIR/report.html
  bool quiet = false;
};

CLI::App* AddParetoCommand(CLI::App* app, ParetoArguments* args);

int RunPareto(const ParetoArguments& args);

}  // namespace stsopt::cli
