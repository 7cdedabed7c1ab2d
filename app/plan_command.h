// `stsopt plan`: solves every leg of a bay at each alpha, writes plan.csv, plan.json and
// summary.md.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "figure_arguments.h"

namespace stsopt::cli {

struct PlanArguments {
  std::string bay;
  std::optional<std::string> alphas;  // default: the bay file's alpha
  std::optional<int> jobs;            // default: the number of cores
  std::optional<double> target_moves_per_hour;
  std::string out;
  std::string backend;
  double time_limit = 0.0;  // [s] per leg, 0: none
  bool no_verify = false;
  bool no_report = false;  // skip DIR/report.html
  bool quiet = false;
  FigureArguments figures;
};

CLI::App* AddPlanCommand(CLI::App* app, PlanArguments* args);

int RunPlan(const PlanArguments& args);

}  // namespace stsopt::cli
