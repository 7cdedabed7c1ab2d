#include "plan_command.h"

#include <cstdio>
#include <filesystem>

#include "backend_argument.h"
#include "cli_common.h"
#include "staged_write.h"
#include "list_arguments.h"
#include "progress_bar.h"
#include "time_limit_argument.h"
#include "stsopt/bay.h"
#include "stsopt/figures.h"
#include "stsopt/report.h"
#include "stsopt/io.h"
#include "stsopt/leg_journal.h"
#include "stsopt/output_directory_lock.h"
#include "stsopt/pareto.h"
#include "stsopt/plan.h"

namespace stsopt::cli {
namespace {

std::string Describe(const LegResult& leg) {
  return "move " + std::to_string(leg.move + 1) + " " + ToString(leg.kind) + ", alpha " +
         AlphaLabel(leg.alpha) + " " + ToString(leg.status) + ", " +
         std::to_string(leg.iterations) + " it";
}

void PrintTotals(const BayPlan& plan) {
  std::printf("stsopt plan: %s, %d moves, %zu solves in %.1f s (%d workers)\n", plan.bay.c_str(),
              plan.moves, plan.legs.size(), plan.wall_time, plan.jobs);
  if (!plan.shard.whole()) {
    std::printf("  shard %d/%d: its %zu legs of %zu\n", plan.shard.index, plan.shard.count,
                plan.legs.size(), plan.alphas.size() * plan.legs_per_alpha);
  }
  for (const PlanTotals& t : plan.totals) {
    if (!t.complete()) {
      std::printf("  alpha %s: %d of %d legs converged, no totals\n", AlphaLabel(t.alpha).c_str(),
                  t.converged, t.legs);
      continue;
    }
    std::printf("  alpha %s: %s moves per hour, %.3g kWh per move, peak %.0f kW, %.0f s and "
                "%.4g kWh in all, %d of %d legs verified\n",
                AlphaLabel(t.alpha).c_str(), MovesPerHourText(t.moves_per_hour).c_str(),
                t.energy_per_move / 3.6e6,
                t.peak_power / 1000.0, t.time, t.energy / 3.6e6, t.verified, t.legs);
  }
  if (plan.target && plan.target->met) {
    std::printf("  target %.2f moves per hour: alpha %s, %s moves per hour, %.3g kWh per move\n",
                plan.target->target, AlphaLabel(plan.target->alpha).c_str(),
                MovesPerHourText(plan.target->moves_per_hour).c_str(),
                plan.target->energy_per_move / 3.6e6);
  }
}

}  // namespace

CLI::App* AddPlanCommand(CLI::App* app, PlanArguments* args, PlanMergeArguments* merge,
                         CLI::App** merge_command) {
  CLI::App* command = app->add_subcommand(
      "plan", "Plan a whole bay: solve and verify every leg (laden, and the empty spreader back) "
              "at each alpha, and write DIR/plan.csv, plan.json and summary.md.");
  // Not ->required(): `stsopt plan merge DIR...` has none.
  command->add_option("bay", args->bay, "Bay JSON file (README, \"Bay plans\")");
  command->add_option("--alphas", args->alphas,
                      "start:step:stop or a comma list, each in (0, 1] (default: the bay "
                      "file's alpha, 0.5 when it has none)");
  command->add_option("--target-moves-per-hour", args->target_moves_per_hour,
                      "Pick the cheapest alpha (least bay energy) whose moves per hour reach "
                      "R, bisecting between the alphas that bracket it (at most 3 more); exit 3 "
                      "when none does");
  command->add_option("--shard", args->shard,
                      "I/N: solve only part I (from 0) of N of the legs, move m at the k-th alpha "
                      "going to part (k * moves + m) mod N; `stsopt plan merge` joins the parts "
                      "(README, \"Shards\")");
  command->add_option("--jobs", args->jobs,
                      "Worker processes solving legs side by side (default: the number of "
                      "cores)");
  command->add_option("--out", args->out,
                      "Output folder (default results/<bay name>-plan, a shard's "
                      "results/<bay name>-plan-shard-I-of-N), replaced as a whole: it may hold "
                      "only what stsopt writes. Its journal of finished legs lets a rerun of the "
                      "same command skip them");
  AddBackendOption(command, &args->backend);
  AddTimeLimitOption(command, "each leg's solve", &args->time_limit);
  command->add_flag("--no-report", args->no_report,
                    "Do not write DIR/report.html, the interactive HTML report (stsopt report)");
  command->add_flag("--no-verify", args->no_verify,
                    "Do not replay the legs in the time domain (plan.csv says \"skipped\")");
  command->add_flag("--quiet", args->quiet, "No progress and no summary on success");
  args->figures.AddTo(command, "Write the plan's files only");
  *merge_command = AddPlanMergeCommand(command, merge);
  return command;
}

int RunPlan(const PlanArguments& args) {
  if (args.bay.empty()) return Fail(kExitBadInput, "plan: a bay file is required (or plan merge)");
  Bay bay;
  std::string bay_source, error;
  if (!LoadBay(args.bay, &bay, &error, &bay_source)) return Fail(kExitBadInput, error);
  PlanOptions options;
  if (args.alphas && !ParseAlphaList("--alphas", *args.alphas, &options.alphas, &error))
    return Fail(kExitBadInput, error);
  if (args.shard && !ParsePlanShard(*args.shard, &options.shard, &error))
    return Fail(kExitBadInput, "--" + error);
  options.target_moves_per_hour = args.target_moves_per_hour;
  options.jobs = args.jobs ? *args.jobs : CoreCount();
  options.verify = !args.no_verify;
  if (!ApplyBackend(args.backend, &options.solve, &error)) return Fail(kExitBadInput, error);
  options.solve.time_limit = args.time_limit;
  if (!options.IsValid(&error)) return Fail(kExitBadInput, "--" + error);
  FigureOptions figures;
  if (!args.figures.ApplyTo(&figures, &error)) return Fail(kExitBadInput, error);
  std::vector<BayLeg> legs;  // checked before the journal is made: bad input writes nothing
  if (!PlanLegs(bay, &legs, &error)) return Fail(kExitBadInput, args.bay + ": " + error);

  const std::string shard_name =
      options.shard.whole() ? "" : "-shard-" + std::to_string(options.shard.index) + "-of-" +
                                       std::to_string(options.shard.count);
  const std::string out = args.out.empty() ? "results/" + bay.name + "-plan" + shard_name
                                           : args.out;
  // Before the solves, not after them: an unwritable folder should not cost the whole plan.
  if (!CheckReplaceableOutputDirectory(out, &error)) return Fail(kExitOutputFailed, error);
  OutputDirectoryLock lock(out);
  if (!lock.Acquire("stsopt plan", &error)) return Fail(kExitOutputFailed, error);
  // The journal lives in the folder itself, written in place as legs finish (the results are
  // staged and replace the folder at the end, journal included): a killed run leaves it where
  // the rerun looks, beside the previous run's complete results or none.
  LegJournal journal;
  if (!CreateOutputDirectory(out, &error) ||
      !journal.Open((std::filesystem::path(out) / kLegJournalName).string(), &error))
    return Fail(kExitOutputFailed, error);
  options.journal = &journal;

  ProgressBar progress("stsopt plan", args.quiet);
  options.progress = [&](const LegResult& leg, int done, int total) {
    progress.Update(done, total, Describe(leg));
  };
  const BayPlan plan = PlanBay(bay, options, &error);
  progress.Finish();
  if (!plan.journal_error.empty()) return Fail(kExitOutputFailed, plan.journal_error);
  // No legs and no error: a shard with no part of its own (more shards than moves x alphas)
  // writes its empty part, so that the merge finds every shard.
  if (plan.legs.empty() && !error.empty()) return Fail(kExitBadInput, error);
  if (!args.quiet) {
    std::printf("stsopt plan: %d legs solved, %d taken from %s", plan.solved, plan.from_journal,
                journal.path().c_str());
    if (journal.damaged_lines() > 0)
      std::printf(" (%d damaged lines ignored)", journal.damaged_lines());
    std::printf("\n");
  }
  const auto keep_journal = [&](const std::string& staging, std::string* keep_error) {
    return journal.KeepIn(staging, keep_error);
  };
  return WritePlanFolder(out, bay, plan, bay_source, keep_journal, args.figures, args.no_report,
                         args.quiet);
}

int WritePlanFolder(const std::string& out, const Bay& bay, const BayPlan& plan,
                    const std::string& bay_source, const KeepJournal& keep_journal,
                    const FigureArguments& figure_args, bool no_report, bool quiet) {
  std::string error;
  FigureOptions figures;
  if (!figure_args.ApplyTo(&figures, &error)) return Fail(kExitBadInput, error);
  StagedWrite write;
  write.results = [&](const std::string& staging, std::string* write_error) {
    const bool written = plan.shard.whole()
                             ? WritePlanResults(staging, plan, write_error)
                             : WriteShardResults(staging, plan, bay_source, write_error);
    return written && keep_journal(staging, write_error);
  };
  if (plan.shard.whole() && !figure_args.no_figures && plan.converged_count() > 0) {
    write.figures = [&](const std::string& staging, std::vector<std::string>* drawn,
                        std::string* figure_error) {
      return DrawPlanFigures(staging, bay, plan, figures, drawn, figure_error);
    };
  }
  // A shard has no plan.json to report (the merge writes the page).
  const bool write_report = plan.shard.whole() && !no_report;
  write.report = write_report;
  std::vector<std::string> files;
  int exit_code = kExitSolved;
  if (!WriteStagedFolder(out, write, &files, &exit_code)) return exit_code;
  if (!quiet) {
    PrintTotals(plan);
    if (plan.shard.whole()) {
      std::printf("\nwrote %s/plan.csv, plan.json, summary.md%s\n", out.c_str(),
                  write_report ? ", report.html" : "");
    } else {
      std::printf("\nwrote %s/plan.csv, shard.json; join the %d shards with stsopt plan merge\n",
                  out.c_str(), plan.shard.count);
    }
    PrintFigureFiles(files);
  }
  const int total = static_cast<int>(plan.legs.size());
  const int failed = total - plan.converged_count();
  if (failed > 0) {
    return Fail(kExitNotConverged, std::to_string(failed) + " of " + std::to_string(total) +
                                       " leg solves did not converge (see " + out +
                                       "/plan.csv); the plan is written all the same");
  }
  if (plan.target && !plan.target->met) {
    char target[32];
    std::snprintf(target, sizeof target, "%.1f", plan.target->target);
    return Fail(kExitNotConverged,
                std::string("no alpha tried reaches the target of ") + target +
                    " moves per hour with every leg converged (see " + out +
                    "/summary.md for the rates); the plan is written all the same");
  }
  const int unverified = plan.verify ? total - plan.verified_count() : 0;
  if (unverified > 0) {
    std::fprintf(stderr, "stsopt: %d of %d legs are NOT verified (see %s/plan.json, "
                 "\"not_verified\"); the plan is written all the same\n", unverified, total,
                 out.c_str());
    return kExitNotVerified;
  }
  return kExitSolved;
}

}  // namespace stsopt::cli
