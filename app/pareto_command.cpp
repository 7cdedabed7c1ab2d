#include "pareto_command.h"

#include <cstdio>

#include "list_arguments.h"
#include "backend_argument.h"
#include "time_limit_argument.h"
#include "cli_common.h"
#include "staged_write.h"
#include "not_verified_advice.h"
#include "progress_bar.h"
#include "sweep_eta.h"
#include "stsopt/figures.h"
#include "stsopt/report.h"
#include "stsopt/io.h"
#include "stsopt/output_directory_lock.h"
#include "stsopt/objective_advice.h"
#include "stsopt/pareto.h"
#include "stsopt/scenario.h"

namespace stsopt::cli {
namespace {

std::string Describe(const ParetoPoint& p) {
  std::string text = "alpha " + AlphaLabel(p.alpha) + " " + ToString(p.status) + ", " +
                     ToString(p.start);
  return text + ", " + std::to_string(p.iterations + p.warm_iterations) + " it";
}

}  // namespace

CLI::App* AddParetoCommand(CLI::App* app, ParetoArguments* args) {
  CLI::App* command = app->add_subcommand(
      "pareto",
      "Sweep alpha: the time/energy Pareto front. Writes DIR/pareto.csv, pareto.json, "
      "tradeoff.md, alpha-X.XX/ for the highlighted alphas, and the figures.");
  command->add_option("scenario", args->scenario,
                      "Scenario JSON file, or a built-in scenario: paper, post-panamax-discharge, megamax-load")
      ->required();
  command->add_option("--alphas", args->alphas,
                      "start:step:stop or a comma list, each in (0, 1] (default 0.01:0.01:0.99)");
  command->add_option("--highlight", args->highlight,
                      "Alphas whose solutions are written and drawn, each one of --alphas "
                      "(default: the smallest, the middle and the largest of --alphas)");
  command->add_option("--jobs", args->jobs,
                      "Worker processes solving side by side (default: the number of cores)");
  AddBackendOption(command, &args->backend);
  AddTimeLimitOption(command, "each solve of the sweep", &args->time_limit);
  command->add_option("--out", args->out,
                      "Output folder (default results/<scenario name>), replaced as a whole: "
                      "it may hold only what stsopt writes");
  args->discretization.AddTo(command);
  args->clearance.AddTo(command);
  command->add_option("--chain-length", args->chain_length,
                      "Alphas per continuation chain, each started cold at its middle "
                      "(default 25; fixed by the alphas, so --jobs never changes the front)");
  command->add_flag("--cold", args->cold,
                    "Start every alpha from the built-in guess instead of its neighbour");
  command->add_flag("--no-report", args->no_report,
                    "Do not write DIR/report.html, the interactive HTML report (stsopt report)");
  command->add_flag("--no-verify", args->no_verify,
                    "Do not replay the highlighted solutions in the time domain");
  args->figures.AddTo(command, "Write the data only");
  command->add_flag("--quiet", args->quiet, "No progress and no summary on success");
  return command;
}

int RunPareto(const ParetoArguments& args) {
  Scenario scenario;
  std::string error;
  if (!LoadScenario(args.scenario, &scenario, &error)) return Fail(kExitBadInput, error);
  if (!args.discretization.ApplyTo(&scenario, &error) ||
      !args.clearance.ApplyTo(&scenario, &error))
    return Fail(kExitBadInput, error);

  ParetoOptions options;
  if (!ParseAlphaList("--alphas", args.alphas, &options.alphas, &error))
    return Fail(kExitBadInput, error);
  options.highlight = DefaultHighlights(options.alphas);
  if (args.highlight && !ParseAlphaList("--highlight", *args.highlight, &options.highlight, &error))
    return Fail(kExitBadInput, error);
  options.jobs = args.jobs ? *args.jobs : CoreCount();
  options.chain_length = args.chain_length;
  options.continuation = !args.cold;
  options.verify = !args.no_verify;
  if (!ApplyBackend(args.backend, &options.solve, &error)) return Fail(kExitBadInput, error);
  options.solve.time_limit = args.time_limit;
  if (!options.IsValid(&error)) return Fail(kExitBadInput, "--" + error);

  FigureOptions figures;
  if (!args.figures.ApplyTo(&figures, &error)) return Fail(kExitBadInput, error);
  if (!scenario.IsValid(&error)) return Fail(kExitBadInput, error);  // bad input first
  const std::string out = args.out.empty() ? "results/" + scenario.name : args.out;
  // Before the sweep, not after it: an unwritable folder should not cost the whole sweep.
  if (!CheckReplaceableOutputDirectory(out, &error)) return Fail(kExitOutputFailed, error);
  // Held to the end, from before the sweep: a second run into `out` is refused at once.
  OutputDirectoryLock lock(out);
  if (!lock.Acquire("stsopt pareto", &error)) return Fail(kExitOutputFailed, error);

  // Before solving: a scenario at crane scale without its own objective scales.
  if (!args.quiet) PrintWarning(ObjectiveScaleWarning(scenario, args.scenario));
  ProgressBar progress("stsopt pareto", args.quiet);
  SweepEta eta(static_cast<int>(options.alphas.size()), options.PlannedColdStarts(),
               options.PlannedWorkers());
  options.progress = [&](const ParetoPoint& point, int done, int total) {
    eta.Add(point);
    progress.Update(done, total, Describe(point), eta.SecondsLeft());
  };
  const ParetoFront front = SweepParetoFront(scenario, options, &error);
  progress.Finish();
  if (front.points.empty()) return Fail(kExitBadInput, error);

  // Into a new folder that then replaces `out` whole, as for solve: no alpha-*/ folder or
  // figure of an earlier sweep stays behind.
  StagedWrite write;
  write.results = [&front](const std::string& staging, std::string* write_error) {
    return WriteParetoResults(staging, front, write_error);
  };
  if (!args.figures.no_figures && front.converged_count() > 0) {
    write.figures = [&](const std::string& staging, std::vector<std::string>* drawn,
                        std::string* figure_error) {
      return DrawParetoFigures(staging, front, figures, drawn, figure_error);
    };
  }
  write.report = !args.no_report;
  std::vector<std::string> files;
  int exit_code = kExitSolved;
  if (!WriteStagedFolder(out, write, &files, &exit_code)) return exit_code;

  if (!args.quiet) {
    std::printf("%s", front.Report().c_str());
    std::printf("\nwrote %s/pareto.csv, pareto.json, tradeoff.md%s", out.c_str(),
                args.no_report ? "" : ", report.html");
    for (const Solution& s : front.highlighted)
      if (s.summary.converged()) std::printf(", %s/", AlphaDirectoryName(s.scenario.alpha).c_str());
    std::printf("\n");
    PrintFigureFiles(files);
  }
  const int failed = static_cast<int>(front.points.size()) - front.converged_count();
  if (failed > 0) {
    return Fail(kExitNotConverged,
                std::to_string(failed) + " of " + std::to_string(front.points.size()) +
                    " alphas did not converge (see pareto.csv)");
  }
  // Every highlighted solution that is NOT verified is named; the next step follows the deepest.
  const std::vector<size_t> failing = front.NotVerifiedDeepestLast();
  if (!failing.empty()) {
    const size_t worst = failing.back();
    for (size_t i : failing) {
      if (i == worst) continue;
      std::fprintf(stderr, "stsopt: the solution at alpha %s is NOT verified: %s\n",
                   AlphaLabel(front.highlighted[i].scenario.alpha).c_str(),
                   front.verifications[i].reason.c_str());
    }
    std::string rerun = "stsopt pareto " + args.scenario;
    if (args.alphas != ParetoArguments{}.alphas) rerun += " --alphas " + args.alphas;
    if (!args.out.empty()) rerun += " --out " + args.out;
    const std::string which =
        failing.size() == 1 ? ""
                            : "; " + std::to_string(failing.size()) + " of the " +
                                  std::to_string(front.highlighted.size()) +
                                  " highlighted solutions are NOT verified, and the next step "
                                  "follows this one, the deepest";
    return NotVerified("the solution at alpha " + AlphaLabel(front.highlighted[worst].scenario.alpha),
                       front.verifications[worst],
                       "every result is written all the same (its solution.json says "
                       "\"verified\": false)" + which,
                       NotVerifiedAdvice(front.highlighted[worst].scenario,
                                         front.verifications[worst], rerun));
  }
  return kExitSolved;
}

}  // namespace stsopt::cli
