#include "solve_command.h"

#include <unistd.h>

#include <cstdio>
#include <optional>

#include "backend_argument.h"
#include "cli_common.h"
#include "staged_write.h"
#include "not_verified_advice.h"
#include "solve_progress.h"
#include "time_limit_argument.h"
#include "stsopt/figures.h"
#include "stsopt/io.h"
#include "stsopt/output_directory_lock.h"
#include "stsopt/objective_advice.h"
#include "stsopt/pareto.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt::cli {
namespace {

void PrintSolution(const Solution& s) {
  std::printf("stsopt solve: %s, alpha %.4g, %s\n", s.scenario.name.c_str(), s.scenario.alpha,
              DiscretizationLabel(s.scenario.discretization).c_str());
  std::printf("%s", ResultReport(s).c_str());
  std::printf("\n%s", s.summary.FullReport().c_str());
}

}  // namespace

CLI::App* AddSolveCommand(CLI::App* app, SolveArguments* args) {
  CLI::App* command = app->add_subcommand(
      "solve", "Solve one transfer, verify it by a time-domain replay of its inputs, and write "
               "DIR/solution.json, DIR/trajectory.csv and the figures.");
  command->add_option("scenario", args->scenario,
                      "Scenario JSON file, or a built-in scenario: paper, post-panamax-discharge, megamax-load")
      ->required();
  command->add_option("--alpha", args->alpha,
                      "Weight of time against energy, in (0, 1]; overrides the scenario's");
  args->discretization.AddTo(command);
  args->clearance.AddTo(command);
  command->add_option("--out", args->out,
                      "Output folder (default results/<scenario name>-alpha-<alpha>), replaced "
                      "as a whole: it may hold only what stsopt writes");
  command->add_option("--ipopt-option", args->ipopt_options,
                      "Expert IPOPT option as key=value; may be repeated, e.g. "
                      "--ipopt-option max_iter=500 --ipopt-option tol=1e-10")
      // One key=value per occurrence: a greedy list would swallow the scenario after it.
      ->allow_extra_args(false);
  AddBackendOption(command, &args->backend);
  AddTimeLimitOption(command, "the solve", &args->time_limit);
  command->add_option("--print-level", args->print_level,
                      "IPOPT print level 0..12 (default 0: silent)");
  command->add_flag("--quiet", args->quiet, "Print nothing on success");
  command->add_flag("--no-verify", args->no_verify,
                    "Skip the time-domain replay; solution.json then has \"verification\": null "
                    "and the exit code does not depend on it");
  args->figures.AddTo(command, "Write the solution only");
  return command;
}

int RunSolve(const SolveArguments& args) {
  Scenario scenario;
  std::string error;
  if (!LoadScenario(args.scenario, &scenario, &error)) return Fail(kExitBadInput, error);
  if (args.alpha) scenario.alpha = *args.alpha;
  if (!args.discretization.ApplyTo(&scenario, &error) ||
      !args.clearance.ApplyTo(&scenario, &error))
    return Fail(kExitBadInput, error);

  SolveOptions options;
  options.print_level = args.print_level;
  options.time_limit = args.time_limit;
  if (!ApplyBackend(args.backend, &options, &error) ||
      !ParseIpoptOptions(args.ipopt_options, &options.ipopt_options, &error) ||
      !options.IsValid(&error))
    return Fail(kExitBadInput, error);
  FigureOptions figures;
  if (!args.figures.ApplyTo(&figures, &error)) return Fail(kExitBadInput, error);
  if (!scenario.IsValid(&error)) return Fail(kExitBadInput, error);  // bad input first
  // Not pareto's results/<name>: a solve after a sweep must not replace the sweep.
  const std::string out = args.out.empty()
                              ? "results/" + scenario.name + "-alpha-" + AlphaLabel(scenario.alpha)
                              : args.out;
  // Before the solve, not after it: an unwritable folder should not cost the whole solve.
  if (!CheckReplaceableOutputDirectory(out, &error)) return Fail(kExitOutputFailed, error);
  // Held to the end, from before the work: a second run into `out` is refused at once.
  OutputDirectoryLock lock(out);
  if (!lock.Acquire("stsopt solve", &error)) return Fail(kExitOutputFailed, error);

  // Before solving: a scenario at crane scale without its own objective scales.
  if (!args.quiet) PrintWarning(ObjectiveScaleWarning(scenario, args.scenario));
  // On a terminal a line shows where IPOPT is; IPOPT's own output (--print-level) replaces it.
  SolveProgressLine progress(stderr, isatty(STDERR_FILENO) == 1 && args.print_level == 0,
                             args.quiet);
  options.progress = [&progress](const SolveProgress& p) { progress.Update(p); };
  const Solution solution = Solve(scenario, options);
  progress.Finish();
  if (solution.summary.status == SolveStatus::kInvalidInput)
    return Fail(kExitBadInput, solution.summary.message);
  if (!solution.summary.converged()) {
    std::fprintf(stderr, "stsopt: the solve did not converge: %s (%s status %s) after %d "
                 "iterations\nstsopt: diagnosis: %s\n", ToString(solution.summary.status),
                 OptimizerName(solution.summary.backend), solution.summary.solver_status.c_str(), solution.summary.iterations,
                 solution.summary.message.c_str());
    return kExitNotConverged;
  }
  // Verified before writing, so that the file carries the verdict with the solution.
  std::optional<Verification> verification;
  Replay drive_replay;  // the one that decided, drawn beside the plan
  if (!args.no_verify) verification = Verify(solution, {}, &drive_replay);
  const Verification* written = verification ? &*verification : nullptr;
  // Everything goes into a new folder that then replaces `out` whole: no figure of an earlier
  // run stays behind, and an interrupted run leaves the earlier one as it was.
  StagedWrite write;
  write.results = [&](const std::string& staging, std::string* write_error) {
    return WriteSolution(staging, solution, written, write_error);
  };
  if (!args.figures.no_figures) {
    // The path the crane takes beside the plan, unless the replays were skipped.
    write.figures = [&](const std::string& staging, std::vector<std::string>* drawn,
                        std::string* figure_error) {
      const FigureSolution figure{&solution, 0, written ? &drive_replay : nullptr};
      return DrawSolutionFigures(staging, {figure}, figures, drawn, figure_error);
    };
  }
  // A figure that failed still leaves the solution: it is written, as the README promises.
  std::vector<std::string> files;
  int exit_code = kExitSolved;
  if (!WriteStagedFolder(out, write, &files, &exit_code)) return exit_code;
  if (!args.quiet) {
    PrintSolution(solution);
    std::printf("\n%s", written ? VerificationReport(*written).c_str()
                               : "Verification        skipped (--no-verify)\n");
    std::printf("\nwrote %s/solution.json and %s/trajectory.csv\n", out.c_str(), out.c_str());
    PrintFigureFiles(files);
  }
  // A converged solution is written all the same: it is what the method gives, and the file
  // says "verified": false with the reason.
  if (written && !written->verified()) {
    std::string rerun = "stsopt solve " + args.scenario;
    if (args.alpha) rerun += " --alpha " + AlphaLabel(*args.alpha);
    if (!args.out.empty()) rerun += " --out " + args.out;
    return NotVerified("the solution", *written,
                       "it converged, so it is written all the same (" + SolutionJsonPath(out) +
                           " says \"verified\": false)",
                       NotVerifiedAdvice(scenario, *written, rerun));
  }
  return kExitSolved;
}

}  // namespace stsopt::cli
