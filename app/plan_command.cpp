#include "plan_command.h"

#include <cstdio>

#include "backend_argument.h"
#include "cli_common.h"
#include "list_arguments.h"
#include "progress_bar.h"
#include "time_limit_argument.h"
#include "stsopt/bay.h"
#include "stsopt/figures.h"
#include "stsopt/report.h"
#include "stsopt/io.h"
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
  for (const PlanTotals& t : plan.totals) {
    if (!t.complete()) {
      std::printf("  alpha %s: %d of %d legs converged, no totals\n", AlphaLabel(t.alpha).c_str(),
                  t.converged, t.legs);
      continue;
    }
    std::printf("  alpha %s: %.1f moves per hour, %.3g kWh per move, peak %.0f kW, %.0f s and "
                "%.4g kWh in all, %d of %d legs verified\n",
                AlphaLabel(t.alpha).c_str(), t.moves_per_hour, t.energy_per_move / 3.6e6,
                t.peak_power / 1000.0, t.time, t.energy / 3.6e6, t.verified, t.legs);
  }
  if (plan.target && plan.target->met) {
    std::printf("  target %.1f moves per hour: alpha %s, %.1f moves per hour, %.3g kWh per move\n",
                plan.target->target, AlphaLabel(plan.target->alpha).c_str(),
                plan.target->moves_per_hour, plan.target->energy_per_move / 3.6e6);
  }
}

}  // namespace

CLI::App* AddPlanCommand(CLI::App* app, PlanArguments* args) {
  CLI::App* command = app->add_subcommand(
      "plan", "Plan a whole bay: solve and verify every leg (laden, and the empty spreader back) "
              "at each alpha, and write DIR/plan.csv, plan.json and summary.md.");
  command->add_option("bay", args->bay, "Bay JSON file (README, \"Bay plans\")")->required();
  command->add_option("--alphas", args->alphas,
                      "start:step:stop or a comma list, each in (0, 1] (default: the bay "
                      "file's alpha, 0.5 when it has none)");
  command->add_option("--target-moves-per-hour", args->target_moves_per_hour,
                      "Pick the cheapest alpha (least bay energy) whose moves per hour reach "
                      "R, bisecting between the alphas that bracket it (at most 3 more); exit 3 "
                      "when none does");
  command->add_option("--jobs", args->jobs,
                      "Worker processes solving legs side by side (default: the number of "
                      "cores)");
  command->add_option("--out", args->out,
                      "Output folder (default results/<bay name>-plan), replaced as a whole: it "
                      "may hold only what stsopt writes");
  AddBackendOption(command, &args->backend);
  AddTimeLimitOption(command, "each leg's solve", &args->time_limit);
  command->add_flag("--no-report", args->no_report,
                    "Do not write DIR/report.html, the interactive HTML report (stsopt report)");
  command->add_flag("--no-verify", args->no_verify,
                    "Do not replay the legs in the time domain (plan.csv says \"skipped\")");
  command->add_flag("--quiet", args->quiet, "No progress and no summary on success");
  args->figures.AddTo(command, "Write the plan's files only");
  return command;
}

int RunPlan(const PlanArguments& args) {
  Bay bay;
  std::string error;
  if (!LoadBay(args.bay, &bay, &error)) return Fail(kExitBadInput, error);
  PlanOptions options;
  if (args.alphas && !ParseAlphaList("--alphas", *args.alphas, &options.alphas, &error))
    return Fail(kExitBadInput, error);
  options.target_moves_per_hour = args.target_moves_per_hour;
  options.jobs = args.jobs ? *args.jobs : CoreCount();
  options.verify = !args.no_verify;
  if (!ApplyBackend(args.backend, &options.solve, &error)) return Fail(kExitBadInput, error);
  options.solve.time_limit = args.time_limit;
  if (!options.IsValid(&error)) return Fail(kExitBadInput, "--" + error);
  FigureOptions figures;
  if (!args.figures.ApplyTo(&figures, &error)) return Fail(kExitBadInput, error);

  const std::string out = args.out.empty() ? "results/" + bay.name + "-plan" : args.out;
  // Before the solves, not after them: an unwritable folder should not cost the whole plan.
  if (!CheckReplaceableOutputDirectory(out, &error)) return Fail(kExitOutputFailed, error);
  OutputDirectoryLock lock(out);
  if (!lock.Acquire("stsopt plan", &error)) return Fail(kExitOutputFailed, error);

  ProgressBar progress("stsopt plan", args.quiet);
  options.progress = [&](const LegResult& leg, int done, int total) {
    progress.Update(done, total, Describe(leg));
  };
  const BayPlan plan = PlanBay(bay, options, &error);
  progress.Finish();
  if (plan.legs.empty()) return Fail(kExitBadInput, error);

  StagedOutputDirectory staged(out);
  if (!staged.Begin(&error) || !WritePlanResults(staged.staging(), plan, &error))
    return Fail(kExitOutputFailed, error);
  const std::string staging = staged.staging();
  std::vector<std::string> files;
  std::string figure_error;
  const bool drawn_all = args.figures.no_figures || plan.converged_count() == 0 ||
                         DrawPlanFigures(staging, bay, plan, figures, &files, &figure_error);
  // From the staged files themselves, as `stsopt report` reads a folder.
  std::string report_error;
  const bool reported = args.no_report ||
                        WriteHtmlReport(staging, staging + "/" + kHtmlReportFile, &report_error);
  if (!staged.Commit(&error)) return Fail(kExitOutputFailed, error);
  if (!drawn_all) return Fail(kExitOutputFailed, figure_error);
  if (!reported) return Fail(kExitOutputFailed, report_error);
  files = InFolder(files, staging, out);
  if (!args.quiet) {
    PrintTotals(plan);
    std::printf("\nwrote %s/plan.csv, plan.json, summary.md%s\n", out.c_str(),
                args.no_report ? "" : ", report.html");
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
  const int unverified = options.verify ? total - plan.verified_count() : 0;
  if (unverified > 0) {
    std::fprintf(stderr, "stsopt: %d of %d legs are NOT verified (see %s/plan.json, "
                 "\"not_verified\"); the plan is written all the same\n", unverified, total,
                 out.c_str());
    return kExitNotVerified;
  }
  return kExitSolved;
}

}  // namespace stsopt::cli
