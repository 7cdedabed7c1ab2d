#include "report_command.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "cli_common.h"
#include "stsopt/io.h"
#include "stsopt/report.h"

namespace stsopt::cli {

namespace fs = std::filesystem;

CLI::App* AddReportCommand(CLI::App* app, ReportArguments* args) {
  CLI::App* command = app->add_subcommand(
      "report",
      "Write the interactive HTML report of DIR, the output folder of stsopt solve, pareto or "
      "plan: one self-contained page (no network) with the Pareto front, the crane's animation, "
      "the states, inputs and powers against time and x_p, and the verification. Exits 2 when "
      "DIR is not such a folder, 5 when the page cannot be written.");
  command->add_option("directory", args->directory, "The output folder to report on")
      ->required();
  command->add_option("--out", args->out,
                      "The page to write (replaced atomically); default DIR/report.html");
  command->add_flag("--quiet", args->quiet, "Print nothing on success");
  return command;
}

int RunReport(const ReportArguments& args) {
  const std::string out =
      args.out.empty() ? (fs::path(args.directory) / kHtmlReportFile).string() : args.out;
  std::error_code ignored;
  if (fs::is_directory(out, ignored)) return Fail(kExitBadInput, "--out: '" + out + "' is a folder");
  std::string data, error;
  if (!HtmlReportData(args.directory, &data, &error)) return Fail(kExitBadInput, error);
  if (!WriteFileAtomically(out, HtmlReportPage(data), &error))
    return Fail(kExitOutputFailed, error);
  if (!args.quiet) std::printf("stsopt report: wrote %s\n", out.c_str());
  return kExitSolved;
}

}  // namespace stsopt::cli
