// The sweep's figures, drawn by gnuplot (the paper's Figs. 4-8 and the same against time).
#pragma once

#include <string>
#include <vector>

#include "stsopt/convergence.h"
#include "stsopt/pareto.h"

namespace stsopt {

struct FigureOptions {
  std::vector<std::string> formats{"png", "svg"};  // each "png" or "svg"
  std::string gnuplot = "gnuplot";                 // the program, looked up in PATH

  bool IsValid(std::string* error) const;
};

// The figure names, without extension, in the order they are drawn.
const std::vector<std::string>& ParetoFigureNames();

// Draws every figure of ParetoFigureNames() in every format into DIR (e.g. DIR/pareto.png),
// the highlighted alphas in the same colours throughout. The gnuplot scripts, data inline,
// stay in DIR/gnuplot/ so a figure can be restyled and redrawn. Each image appears whole or
// not at all. Fails, naming the figure, when gnuplot is missing, exits non-zero, or writes
// anything to standard error (a warning included); `files` gets the images written.
bool DrawParetoFigures(const std::string& directory, const ParetoFront& front,
                       const FigureOptions& options, std::vector<std::string>* files,
                       std::string* error);

// DIR/convergence.<format>: objective, end position error and end speed error against the
// intervals (log scales), one line per degree and grid, at aux_degree 1 when studied.
bool DrawConvergenceFigure(const std::string& directory, const ConvergenceStudy& study,
                           const FigureOptions& options, std::vector<std::string>* files,
                           std::string* error);

}  // namespace stsopt
