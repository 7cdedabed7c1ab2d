// The figure options every drawing command takes: --format and --no-figures.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "stsopt/figures.h"

namespace stsopt::cli {

struct FigureArguments {
  std::string formats = "png,svg";
  bool no_figures = false;

  // Declares the options on `command`, bound to this; `without` says what --no-figures keeps.
  void AddTo(CLI::App* command, const std::string& without);
  // The formats into *options (nothing to check with --no-figures); the error names the option.
  bool ApplyTo(FigureOptions* options, std::string* error) const;
};

// "figures: a.png b.svg" on standard output; nothing for none.
void PrintFigureFiles(const std::vector<std::string>& files);

}  // namespace stsopt::cli
