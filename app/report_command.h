// `stsopt report DIR [--out FILE]`: the interactive HTML report of a solve's, a sweep's or a
// plan's output folder.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace stsopt::cli {

struct ReportArguments {
  std::string directory;
  std::string out;  // default: DIR/report.html
  bool quiet = false;
};

// Declares the command and its options on `app`, bound to *args.
CLI::App* AddReportCommand(CLI::App* app, ReportArguments* args);

int RunReport(const ReportArguments& args);

}  // namespace stsopt::cli
