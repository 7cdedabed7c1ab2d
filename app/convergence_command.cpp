#include "convergence_command.h"

#include <cstdio>

#include "backend_argument.h"
#include "cli_common.h"
#include "list_arguments.h"
#include "progress_bar.h"
#include "stsopt/convergence.h"
#include "stsopt/figures.h"
#include "stsopt/io.h"
#include "stsopt/output_directory_lock.h"

namespace stsopt::cli {

CLI::App* AddConvergenceCommand(CLI::App* app, ConvergenceArguments* args) {
  CLI::App* command = app->add_subcommand(
      "convergence",
      "Solve one scenario on every combination of intervals, degree, aux_degree and grid, "
      "verify each in the time domain; writes DIR/convergence.csv, convergence.md and the "
      "figure convergence.png.");
  command->add_option("scenario", args->scenario,
                      "Scenario JSON file, or a built-in scenario: paper, post-panamax-discharge, megamax-load")
      ->required();
  command->add_option("--alpha", args->alpha, "Weight of time, in (0, 1] (default the scenario's)");
  command->add_option("--phases", args->phases,
                      "timed_ends or spatial, for every case (default the scenario's, else "
                      "timed_ends)");
  command->add_option("--intervals", args->intervals, "Comma list of N (default 25,50,100,200,400)");
  command->add_option("--degree", args->degrees, "Comma list of collocation degrees (default 1,2,3)");
  command->add_option("--aux-degree", args->aux_degrees,
                      "Comma list of epigraph degrees (default 0,1)");
  command->add_option("--grid", args->grids, "Comma list of grids: uniform, graded (default both)");
  command->add_option("--grading", args->grading,
                      "Grading of the graded grid, 0..1 (default the scenario's)");
  command->add_option("--jobs", args->jobs,
                      "Worker processes solving side by side (default: the number of cores)");
  command->add_option("--max-iterations", args->max_iterations,
                      "IPOPT iterations per case before it counts as not converged (default 500)");
  AddBackendOption(command, &args->backend);
  command->add_option("--out", args->out,
                      "Output folder (default results/<scenario name>-convergence)");
  args->figures.AddTo(command, "Write the tables only");
  command->add_flag("--quiet", args->quiet, "No progress and no summary on success");
  return command;
}

int RunConvergence(const ConvergenceArguments& args) {
  Scenario scenario;
  std::string error;
  if (!LoadScenario(args.scenario, &scenario, &error)) return Fail(kExitBadInput, error);
  if (args.phases) SwitchPhases(&scenario.discretization, *args.phases);
  if (args.grading) scenario.discretization.grading = *args.grading;
  if (!scenario.IsValid(&error)) return Fail(kExitBadInput, error);

  ConvergenceOptions options;
  options.alpha = args.alpha ? *args.alpha : scenario.alpha;
  if (!ParseIntegerList("--intervals", args.intervals, &options.intervals, &error) ||
      !ParseIntegerList("--degree", args.degrees, &options.degrees, &error) ||
      !ParseIntegerList("--aux-degree", args.aux_degrees, &options.aux_degrees, &error) ||
      !ParseNameList("--grid", args.grids, &options.grids, &error))
    return Fail(kExitBadInput, error);
  options.jobs = args.jobs ? *args.jobs : CoreCount();
  if (args.max_iterations) options.solve.max_iterations = *args.max_iterations;
  if (!ApplyBackend(args.backend, &options.solve, &error)) return Fail(kExitBadInput, error);
  if (!options.IsValid(&error)) return Fail(kExitBadInput, "--" + error);
  FigureOptions figures;
  if (!args.figures.ApplyTo(&figures, &error)) return Fail(kExitBadInput, error);
  const std::string out =
      args.out.empty() ? "results/" + scenario.name + "-convergence" : args.out;
  // Before the study, not after it: an unwritable folder should not cost the whole study.
  if (!CheckOutputDirectory(out, &error)) return Fail(kExitOutputFailed, error);
  // Held to the end, from before the study: a second run into `out` is refused at once.
  OutputDirectoryLock lock(out);
  if (!lock.Acquire("stsopt convergence", &error)) return Fail(kExitOutputFailed, error);

  ProgressBar progress("stsopt convergence", args.quiet);
  options.progress = [&](int done, int total) { progress.Update(done, total, "cases"); };
  const ConvergenceStudy study = RunConvergenceStudy(scenario, options, &error);
  progress.Finish();
  if (study.cases.empty()) return Fail(kExitBadInput, error);

  if (!WriteConvergenceResults(out, study, &error)) return Fail(kExitOutputFailed, error);
  std::vector<std::string> files;
  bool any_converged = false;
  for (const ConvergenceCase& c : study.cases) any_converged = any_converged || c.converged();
  if (!args.figures.no_figures && any_converged &&
      !DrawConvergenceFigure(out, study, figures, &files, &error))
    return Fail(kExitOutputFailed, error);
  if (!args.quiet) {
    std::printf("%s", ConvergenceToMarkdown(study).c_str());
    std::printf("\nwrote %s/convergence.csv and convergence.md", out.c_str());
    for (const std::string& file : files) std::printf(", %s", file.c_str());
    std::printf(" (%.1f s)\n", study.wall_time);
  }
  int failed = 0;
  for (const ConvergenceCase& c : study.cases) failed += !c.converged();
  if (failed > 0) {
    return Fail(kExitNotConverged, std::to_string(failed) + " of " +
                                       std::to_string(study.cases.size()) +
                                       " cases did not converge (see convergence.csv)");
  }
  return kExitSolved;
}

}  // namespace stsopt::cli
