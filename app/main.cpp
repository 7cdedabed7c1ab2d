// stsopt: the command-line front end. It parses, calls the library, and writes files.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace {

// Exit codes, documented in --help.
constexpr int kExitSolved = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNotConverged = 3;

struct SolveArguments {
  std::string scenario = "paper";
  std::optional<double> alpha;
  std::optional<int> intervals, degree, aux_degree;
  std::string out;
  std::vector<std::string> ipopt_options;
  int print_level = 0;
  bool quiet = false;
};

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "stsopt: %s\n", message.c_str());
  return code;
}

bool ParseIpoptOptions(const std::vector<std::string>& pairs,
                       std::map<std::string, std::string>* options, std::string* error) {
  for (const std::string& pair : pairs) {
    const size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == pair.size()) {
      *error = "--ipopt-option: expected key=value, got '" + pair + "'";
      return false;
    }
    (*options)[pair.substr(0, eq)] = pair.substr(eq + 1);
  }
  return true;
}

void PrintSolution(const stsopt::Solution& s) {
  std::printf("stsopt solve: %s, alpha %.4g, N %d, degree %d, aux_degree %d\n",
              s.scenario.name.c_str(), s.scenario.alpha, s.scenario.discretization.intervals,
              s.scenario.discretization.degree, s.scenario.discretization.aux_degree);
  std::printf("  objective    %.6f\n", s.summary.objective);
  std::printf("  final time   %.4f s\n", s.final_time);
  std::printf("  energy       %.4f J  (trolley %.4f J, hoist %.4f J)\n", s.energy_total(),
              s.energy_trolley, s.energy_hoist);
  std::printf("\n%s", s.summary.FullReport().c_str());
}

int RunSolve(const SolveArguments& args) {
  stsopt::Scenario scenario;
  std::string error;
  if (!stsopt::LoadScenario(args.scenario, &scenario, &error)) return Fail(kExitBadInput, error);
  if (args.alpha) scenario.alpha = *args.alpha;
  if (args.intervals) scenario.discretization.intervals = *args.intervals;
  if (args.degree) scenario.discretization.degree = *args.degree;
  if (args.aux_degree) scenario.discretization.aux_degree = *args.aux_degree;
  if (!scenario.IsValid(&error)) return Fail(kExitBadInput, error);

  stsopt::SolveOptions options;
  options.print_level = args.print_level;
  if (!ParseIpoptOptions(args.ipopt_options, &options.ipopt_options, &error) ||
      !options.IsValid(&error))
    return Fail(kExitBadInput, error);

  const stsopt::Solution solution = stsopt::Solve(scenario, options);
  if (solution.summary.solver_status == "Invalid_Option")
    return Fail(kExitBadInput, solution.summary.message);
  if (!solution.summary.converged()) {
    std::fprintf(stderr, "stsopt: the solve did not converge: %s (IPOPT status %s) after %d "
                 "iterations\nstsopt: diagnosis: %s\n", stsopt::ToString(solution.summary.status),
                 solution.summary.solver_status.c_str(), solution.summary.iterations,
                 solution.summary.message.c_str());
    return kExitNotConverged;
  }
  const std::string out = args.out.empty() ? "results/" + scenario.name : args.out;
  if (!stsopt::WriteSolution(out, solution, &error)) return Fail(kExitBadInput, error);
  if (!args.quiet) {
    PrintSolution(solution);
    std::printf("\nwrote %s/solution.json and %s/trajectory.csv\n", out.c_str(), out.c_str());
  }
  return kExitSolved;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "stsopt: time- and energy-optimal trajectories for ship-to-shore container cranes.\n"
      "Minimises alpha * time + (1 - alpha) * energy with energy regeneration, by direct\n"
      "Legendre collocation in the payload position x_p and IPOPT.\n\n"
      "Exit codes: 0 solved, 2 bad input, 3 the solver did not converge."};
  // At most one command; none is reported below. require_subcommand(1) would be checked before
  // unknown arguments and answer "stsopt --bogus" with "A subcommand is required".
  app.require_subcommand(0, 1);
  // --help lists every command's options too; solve --help still prints just solve's.
  app.set_help_flag();
  app.set_help_all_flag("-h,--help", "Print this help message and exit");

  SolveArguments solve;
  CLI::App* solve_command = app.add_subcommand(
      "solve", "Solve one transfer; writes DIR/solution.json and DIR/trajectory.csv.");
  solve_command->add_option("scenario", solve.scenario,
                            "Scenario JSON file, or 'paper' for the built-in paper scenario")
      ->required();
  solve_command->add_option("--alpha", solve.alpha,
                            "Weight of time against energy, in (0, 1]; overrides the scenario's");
  solve_command->add_option("--intervals", solve.intervals,
                            "Number N of grid intervals in x_p (>= 2; default 100)");
  solve_command->add_option("--degree", solve.degree,
                            "Legendre collocation points per interval, 1..5 (default 1)");
  solve_command->add_option("--aux-degree", solve.aux_degree,
                            "Degree of the epigraph polynomials z_T, z_H per interval, 0..3 "
                            "(default 1, the paper's linear z; 0 is piecewise constant)");
  solve_command->add_option("--out", solve.out,
                            "Output folder (default results/<scenario name>)");
  solve_command->add_option("--ipopt-option", solve.ipopt_options,
                            "Expert IPOPT option as key=value; may be repeated, e.g. "
                            "--ipopt-option max_iter=500 --ipopt-option tol=1e-10");
  solve_command->add_option("--print-level", solve.print_level,
                            "IPOPT print level 0..12 (default 0: silent)");
  solve_command->add_flag("--quiet", solve.quiet, "Print nothing on success");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the help, or the error with a usage hint
    return code == 0 ? 0 : kExitBadInput;
  }
  if (solve_command->parsed()) return RunSolve(solve);
  return Fail(kExitBadInput, "no command given; see stsopt --help");
}
