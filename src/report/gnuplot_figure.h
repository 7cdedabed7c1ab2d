// One gnuplot figure: its script (terminal set-up, inline data, plot commands) written to
// DIR/gnuplot/<name>.gp and drawn into DIR/<name>.<format>, whole or not at all.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "stsopt/figures.h"

namespace stsopt::report {

struct GnuplotFigure {
  std::string name;   // file name without extension
  std::string title;  // for the script's header comment
  int width = 900, height = 600;
  std::string body;   // everything after the terminal set-up
};

// A gnuplot datablock $name of two-column rows.
std::string DataBlock(const std::string& name, const std::vector<std::array<double, 2>>& rows);

// "set <axis>range [*:*]\n" (autoscale, also undoing an earlier panel's range), or a range
// around the values when they span nothing (one point, a constant): gnuplot would warn "empty
// range" there, and a warning fails the figure.
std::string AxisRange(const std::string& axis, const std::vector<double>& values);

// Okabe-Ito colours, told apart by colour-blind readers too; index wraps around.
const char* SeriesColour(size_t index);

// Writes the script and draws it in every format of `options`; fails, naming the script, when
// gnuplot is missing, exits non-zero, or writes anything to standard error.
bool DrawFigure(const std::string& directory, const GnuplotFigure& figure,
                const FigureOptions& options, std::vector<std::string>* files,
                std::string* error);

}  // namespace stsopt::report
