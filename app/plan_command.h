// `stsopt plan`: solves every leg of a bay at each alpha, writes plan.csv, plan.json and
// summary.md.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>

#include "figure_arguments.h"
#include "plan_merge_command.h"
#include "stsopt/bay.h"
#include "stsopt/plan.h"

namespace stsopt::cli {

struct PlanArguments {
  std::string bay;
  std::optional<std::string> alphas;  // default: the bay file's alpha
  std::optional<int> jobs;            // default: the number of cores
  std::optional<double> target_moves_per_hour;
  std::optional<std::string> shard;  // "I/N"
  std::string out;
  std::string backend;
  double time_limit = 0.0;  // [s] per leg, 0: none
  bool no_verify = false;
  bool no_report = false;  // skip DIR/report.html
  bool quiet = false;
  FigureArguments figures;
};

// With its subcommand `plan merge` (plan_merge_command.h), into *merge_command.
CLI::App* AddPlanCommand(CLI::App* app, PlanArguments* args, PlanMergeArguments* merge,
                         CLI::App** merge_command);

int RunPlan(const PlanArguments& args);

// The plan's folder, staged and committed as a whole: plan.csv, plan.json, summary.md, the
// figures and report.html (a shard: plan.csv and shard.json), and the journal that `keep_journal` puts into the
// staged folder; then the totals on standard output and the exit code the plan's legs earn.
// Called with `out`'s lock held.
using KeepJournal = std::function<bool(const std::string& staging, std::string* error)>;
int WritePlanFolder(const std::string& out, const Bay& bay, const BayPlan& plan,
                    const std::string& bay_source, const KeepJournal& keep_journal,
                    const FigureArguments& figures, bool no_report, bool quiet);

}  // namespace stsopt::cli
