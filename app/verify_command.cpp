#include "verify_command.h"

#include <cstdio>

#include "cli_common.h"
#include "stsopt/io.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt::cli {

CLI::App* AddVerifyCommand(CLI::App* app, VerifyArguments* args) {
  CLI::App* command = app->add_subcommand(
      "verify", "Replay the solution in DIR/solution.json (written by solve) in the time domain "
                "and print the verification report. Exits 0 when verified, 4 when not, 2 when "
                "the file cannot be read, 5 when --write cannot write it.");
  command->add_option("directory", args->directory, "Folder holding solution.json")->required();
  command->add_flag("--write", args->write,
                    "Store the verification in DIR/solution.json (replaced whole, atomically)");
  command->add_flag("--quiet", args->quiet,
                    "Print nothing on standard output (a solution that is not verified is still "
                    "reported on standard error)");
  return command;
}

int RunVerify(const VerifyArguments& args) {
  Solution solution;
  std::string error;
  if (!ReadSolution(args.directory, &solution, &error)) return Fail(kExitBadInput, error);
  const std::string path = SolutionJsonPath(args.directory);
  // Before the replay: --write into a folder that cannot take it fails at once.
  if (args.write && !CheckOutputDirectory(args.directory, &error))
    return Fail(kExitOutputFailed, error);

  const Verification verification = Verify(solution);
  // The folder's trajectory.csv holds the same trajectory, so solution.json alone is replaced.
  if (args.write && !WriteSolutionJson(args.directory, solution, &verification, &error))
    return Fail(kExitOutputFailed, error);
  if (!args.quiet) {
    const Scenario& s = solution.scenario;
    std::printf("stsopt verify: %s: %s, alpha %.4g, N %d, degree %d, aux_degree %d, objective "
                "%.6f\n\n%s",
                path.c_str(), s.name.c_str(), s.alpha, s.discretization.intervals,
                s.discretization.degree, s.discretization.aux_degree, solution.summary.objective,
                VerificationReport(verification).c_str());
    if (args.write) std::printf("\nwrote the verification into %s\n", path.c_str());
  }
  if (!verification.verified()) return NotVerified(path, verification, "");
  return kExitSolved;
}

}  // namespace stsopt::cli
