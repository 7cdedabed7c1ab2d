// `stsopt animate DIR --out move.gif`: the move in DIR/solution.json as an animated GIF.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace stsopt::cli {

struct AnimateArguments {
  std::string directory;
  std::string out;
  int fps = 20;
  double speed = 1.0;
  std::string size = "960x540";
  bool quiet = false;
};

// Declares the command and its options on `app`, bound to *args.
CLI::App* AddAnimateCommand(CLI::App* app, AnimateArguments* args);

int RunAnimate(const AnimateArguments& args);

}  // namespace stsopt::cli
