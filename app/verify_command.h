// `stsopt verify DIR`: replays the solution in DIR/solution.json in the time domain.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace stsopt::cli {

struct VerifyArguments {
  std::string directory;
  bool write = false;
  bool quiet = false;
};

// Declares the command and its options on `app`, bound to *args.
CLI::App* AddVerifyCommand(CLI::App* app, VerifyArguments* args);

int RunVerify(const VerifyArguments& args);

}  // namespace stsopt::cli
