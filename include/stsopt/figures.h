// The figures of a sweep or a solve, drawn by gnuplot (the paper's Figs. 4-8, the powers, and
// the same against time).
#pragma once

#include <string>
#include <vector>

#include "stsopt/convergence.h"
#include "stsopt/pareto.h"
#include "stsopt/plan.h"

namespace stsopt {

struct FigureOptions {
  std::vector<std::string> formats{"png", "svg"};  // each "png" or "svg"
  std::string gnuplot = "gnuplot";                 // the program, looked up in PATH

  bool IsValid(std::string* error) const;
};

// One solution on the trajectory figures, in the colour SeriesColour(colour) (highlight
// position), with its drive replay (the path the crane really takes, from Verify) dashed
// beside the plan when `drive_replay` is given.
struct FigureSolution {
  const Solution* solution = nullptr;
  size_t colour = 0;
  const Replay* drive_replay = nullptr;
};

// The figure names, without extension, in the order they are drawn: the trajectory figures
// of solutions, and the sweep's (the front first, then the trajectory figures).
const std::vector<std::string>& SolutionFigureNames();
const std::vector<std::string>& ParetoFigureNames();

// Draws every figure of SolutionFigureNames() in every format into DIR, as DrawParetoFigures
// does: the path over the stacks, the forces, the energy, rope and sway against x_p, the
// powers and everything against t. Axes in kWh, kW and kN at crane scale, J, W and N at lab
// scale (util/human_units decides from the largest magnitude drawn); m and s always. The
// solutions share one scenario (its stacks are drawn); nothing is drawn for none.
bool DrawSolutionFigures(const std::string& directory,
                         const std::vector<FigureSolution>& solutions,
                         const FigureOptions& options, std::vector<std::string>* files,
                         std::string* error);

// Draws every figure of ParetoFigureNames() in every format into DIR (e.g. DIR/pareto.png),
// the highlighted alphas in the same colours throughout, each verified one with its drive
// replay. The front is drawn relative to the slowest time and the fastest energy, or absolute
// (s and kWh or J) when any energy is <= 0. The gnuplot scripts, data inline,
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

// A bay plan's figures, "plan_tradeoff" and "bay_profile", in every format into DIR:
// kWh per move against moves per hour, one labelled point per alpha with every leg converged
// (and the target's rate and choice, when searched; not drawn when no alpha is complete), and
// the bay's stacks at the start (hull and hatch covers, boxes aboard, lane decks, the rail) with
// every converged laden leg's planned path at one alpha: the target's choice, else the lowest
// complete alpha, else the lowest. Fails as DrawParetoFigures does.
const std::vector<std::string>& PlanFigureNames();
bool DrawPlanFigures(const std::string& directory, const Bay& bay, const BayPlan& plan,
                     const FigureOptions& options, std::vector<std::string>* files,
                     std::string* error);

}  // namespace stsopt
