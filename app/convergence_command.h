// `stsopt convergence`: one scenario on many discretizations, each solve verified.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "figure_arguments.h"

namespace stsopt::cli {

struct ConvergenceArguments {
  std::string scenario = "paper";
  std::optional<double> alpha;
  std::string intervals = "25,50,100,200,400";
  std::string degrees = "1,2,3";
  std::string aux_degrees = "0,1";
  std::string grids = "uniform,graded";
  std::optional<double> grading;
  std::optional<std::string> phases;
  std::optional<int> jobs;  // default: the number of cores
  std::optional<int> max_iterations;
  std::string out;
  FigureArguments figures;
  std::string backend;
  bool quiet = false;
};

CLI::App* AddConvergenceCommand(CLI::App* app, ConvergenceArguments* args);

int RunConvergence(const ConvergenceArguments& args);

}  // namespace stsopt::cli
