// stsopt: the command-line front end. It parses, calls the library, and writes files; each
// command lives in its own <command>_command.cpp.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "alpha_command.h"
#include "animate_command.h"
#include "cli_common.h"
#include "convergence_command.h"
#include "option_suggestion.h"
#include "pareto_command.h"
#include "plan_command.h"
#include "report_command.h"
#include "solve_command.h"
#include "verify_command.h"

int main(int argc, char** argv) {
  using namespace stsopt::cli;
  CLI::App app{
      "stsopt: time- and energy-optimal trajectories for ship-to-shore container cranes.\n"
      "Minimises alpha * time + (1 - alpha) * energy with energy regeneration, by direct\n"
      "Legendre collocation in the payload position x_p and IPOPT, and verifies every solution\n"
      "by replaying its inputs through the time-domain model.\n\n" +
      std::string(kExitCodesHelp) + "\n"};
  // At most one command; none is reported below. require_subcommand(1) would be checked before
  // unknown arguments and answer "stsopt --bogus" with "A subcommand is required".
  app.require_subcommand(0, 1);
  // --help lists every command's options too; solve --help still prints just solve's.
  app.set_help_flag();
  app.set_help_all_flag("-h,--help", "Print this help message and exit");

  SolveArguments solve;
  CLI::App* solve_command = AddSolveCommand(&app, &solve);
  ConvergenceArguments convergence;
  CLI::App* convergence_command = AddConvergenceCommand(&app, &convergence);
  ParetoArguments pareto;
  CLI::App* pareto_command = AddParetoCommand(&app, &pareto);
  VerifyArguments verify;
  CLI::App* verify_command = AddVerifyCommand(&app, &verify);
  AlphaArguments alpha;
  CLI::App* alpha_command = AddAlphaCommand(&app, &alpha);
  PlanArguments plan;
  PlanMergeArguments plan_merge;
  CLI::App* plan_merge_command = nullptr;
  CLI::App* plan_command = AddPlanCommand(&app, &plan, &plan_merge, &plan_merge_command);
  AnimateArguments animate;
  CLI::App* animate_command = AddAnimateCommand(&app, &animate);
  ReportArguments report;
  CLI::App* report_command = AddReportCommand(&app, &report);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // A mistyped option gets its likely spelling, before CLI11's own message.
    const std::string unknown = e.get_exit_code() == 0 ? "" : UnknownOptionMessage(app, argc, argv);
    if (!unknown.empty()) std::fprintf(stderr, "stsopt %s\n", unknown.c_str());
    const int code = app.exit(e);  // prints the help, or the error with a usage hint
    return code == 0 ? 0 : kExitBadInput;
  }
  if (solve_command->parsed()) return RunSolve(solve);
  if (pareto_command->parsed()) return RunPareto(pareto);
  if (convergence_command->parsed()) return RunConvergence(convergence);
  if (verify_command->parsed()) return RunVerify(verify);
  if (alpha_command->parsed()) return RunAlpha(alpha);
  if (plan_merge_command->parsed()) return RunPlanMerge(plan_merge);
  if (plan_command->parsed()) return RunPlan(plan);
  if (animate_command->parsed()) return RunAnimate(animate);
  if (report_command->parsed()) return RunReport(report);
  return Fail(kExitBadInput, "no command given; see stsopt --help");
}
