#include "verify_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <vector>

#include "cli_common.h"
#include "not_verified_advice.h"
#include "stsopt/io.h"
#include "stsopt/output_directory_lock.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt::cli {
namespace {

namespace fs = std::filesystem;

// What `verify PATH` checks: PATH's solution, the folder of PATH when it names a solution.json,
// or, in a pareto folder (no solution.json of its own), each alpha-*/ folder holding one.
std::vector<std::string> SolutionFolders(const std::string& path) {
  std::error_code ignored;
  const fs::path given(path);
  if (SolutionFolderOf(path) != path) return {SolutionFolderOf(path)};
  if (fs::exists(SolutionJsonPath(path), ignored) || !fs::is_directory(given, ignored))
    return {path};
  std::vector<std::string> folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(given, ignored)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory(ignored) && name.rfind("alpha-", 0) == 0 &&
        fs::exists(SolutionJsonPath(entry.path().string()), ignored))
      folders.push_back(entry.path().string());
  }
  std::sort(folders.begin(), folders.end());
  return folders.empty() ? std::vector<std::string>{path} : folders;
}

int VerifyFolder(const std::string& directory, const VerifyArguments& args) {
  Solution solution;
  std::string error;
  if (!ReadSolution(directory, &solution, &error)) return Fail(kExitBadInput, error);
  const std::string path = SolutionJsonPath(directory);
  // Before the replay: --write into a folder that cannot take it fails at once.
  if (args.write && !CheckOutputDirectory(directory, &error))
    return Fail(kExitOutputFailed, error);

  const Verification verification = Verify(solution);
  // The folder's trajectory.csv holds the same trajectory; both are written all the same, so
  // that files from before the phase column (issue 9) become a matching pair in today's format.
  if (args.write && !WriteSolution(directory, solution, &verification, &error))
    return Fail(kExitOutputFailed, error);
  if (!args.quiet) {
    const Scenario& s = solution.scenario;
    std::printf("stsopt verify: %s: %s, alpha %.4g, %s, objective %.6f\n", path.c_str(),
                s.name.c_str(), s.alpha, DiscretizationLabel(s.discretization).c_str(),
                solution.summary.objective);
    // The bound the NLP had, as solution.json records it: a plan at it is the grid's, not the
    // crane's.
    if (solution.resolution_bound > 0.0) {
      std::printf("resolution bound: every interval within %.3g sway periods (%s), %d "
                  "interval%s at it\n",
                  solution.resolution_bound,
                  solution.resolution_bound_automatic ? "set automatically"
                                                      : "discretization.max_interval_periods",
                  solution.intervals_at_resolution_bound,
                  solution.intervals_at_resolution_bound == 1 ? "" : "s");
    }
    std::printf("\n%s", VerificationReport(verification).c_str());
    if (args.write) std::printf("\nwrote the verification into %s\n", path.c_str());
  }
  if (!verification.verified()) {
    // The folder does not say which file the scenario came from; a built-in one has its name.
    const std::vector<std::string> built_in = BuiltInScenarioNames();
    const Scenario& s = solution.scenario;
    const bool named = std::find(built_in.begin(), built_in.end(), s.name) != built_in.end();
    const std::string rerun = "stsopt solve " + (named ? s.name : "SCENARIO.json") +
                              " --alpha " + AlphaLabel(s.alpha);
    return NotVerified(path, verification, "", NotVerifiedAdvice(s, verification, rerun));
  }
  return kExitSolved;
}

}  // namespace

CLI::App* AddVerifyCommand(CLI::App* app, VerifyArguments* args) {
  CLI::App* command = app->add_subcommand(
      "verify", "Replay the solution in DIR/solution.json (written by solve) in the time domain "
                "and print the verification report; DIR may also be the solution.json itself, "
                "or a pareto folder, whose alpha-*/ solutions are verified one by one. Exits 0 "
                "when verified, 4 when not, 2 when a file cannot be read, 5 when --write "
                "cannot write it (the worst of these over a pareto folder).");
  command->add_option("directory", args->directory,
                      "Folder holding solution.json, the solution.json, or a pareto folder")
      ->required();
  command->add_flag("--write", args->write,
                    "Store the verification in DIR/solution.json (replaced whole, atomically)");
  command->add_flag("--quiet", args->quiet,
                    "Print nothing on standard output (a solution that is not verified is still "
                    "reported on standard error)");
  return command;
}

int RunVerify(const VerifyArguments& args) {
  // Over several folders the exit code is the worst outcome: unreadable input (2) and an
  // unwritable folder (5) outrank a solution that is not verified (4).
  auto rank = [](int code) {
    return code == kExitBadInput ? 3 : code == kExitOutputFailed ? 2 : code == kExitSolved ? 0 : 1;
  };
  int worst = kExitSolved;
  const std::vector<std::string> folders = SolutionFolders(args.directory);
  // --write: the folder given is locked as solve and pareto lock theirs (a pareto folder as a
  // whole), so that verify does not rewrite a folder a running solve or sweep is replacing.
  std::error_code ignored;
  const std::string written = SolutionFolderOf(args.directory);
  OutputDirectoryLock lock(written);
  std::string error;
  if (args.write && fs::is_directory(written, ignored) &&
      !lock.Acquire("stsopt verify --write", &error))
    return Fail(kExitOutputFailed, error);
  for (size_t i = 0; i < folders.size(); ++i) {
    if (i > 0 && !args.quiet) std::printf("\n");
    const int code = VerifyFolder(folders[i], args);
    if (rank(code) > rank(worst)) worst = code;
  }
  return worst;
}

}  // namespace stsopt::cli
