// `stsopt plan merge DIR...`: the shards of `stsopt plan --shard I/N` joined into the files one
// unsharded run writes (README, "Shards").
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "figure_arguments.h"

namespace stsopt::cli {

struct PlanMergeArguments {
  std::vector<std::string> shards;
  std::string out;
  bool no_report = false;  // skip OUT/report.html
  bool quiet = false;
  FigureArguments figures;
};

// A subcommand of `plan`.
CLI::App* AddPlanMergeCommand(CLI::App* plan, PlanMergeArguments* args);

int RunPlanMerge(const PlanMergeArguments& args);

}  // namespace stsopt::cli
