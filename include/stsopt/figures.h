// The figures of a sweep or a solve, drawn by gnuplot (the paper's Figs. 4-8, the powers, and
// the same against time), and the animated GIF of one move.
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

// The animated GIF of one solution (`stsopt animate`): frames at times spaced uniformly from 0
// to the final time, each drawing the stacks (and their footprint widening with a container),
// the rail, the trolley, the rope, the payload (its container, or a point) and the path so far.
struct AnimationOptions {
  int fps = 20;        // frames per second of playback, 1..50 (GIF delays are 1/100 s)
  double speed = 1.0;  // playback speed, 0.25..4: 2 plays a 40 s move in 20 s
  int width = 960, height = 540;  // pixels, each 200..4000
  std::string gnuplot = "gnuplot";

  bool IsValid(std::string* error) const;
};

// The most frames a GIF gets: a longer move plays faster than asked (AnimationTiming says).
inline constexpr int kMaxAnimationFrames = 600;

// How a move of `duration` seconds is shown: `frames` at move times duration * i / (frames - 1),
// each shown for delay_centiseconds; `speed` is the playback speed that gives (the one asked,
// up to the rounding of the frame count, or faster when `capped` at kMaxAnimationFrames).
struct AnimationTiming {
  int frames = 0;
  int delay_centiseconds = 0;
  double speed = 0;
  bool capped = false;
};
AnimationTiming AnimationTimingFor(double duration, const AnimationOptions& options);

// The crane's state at time t, linear in t between the trajectory's two points around it (a
// trajectory point's own state where t is one); t is clamped to the trajectory's times.
struct CraneState {
  double t = 0, x_p = 0, dx_p = 0, y_p = 0, dy_p = 0, l = 0, dl = 0, theta = 0, dtheta = 0;
};
CraneState StateAtTime(const std::vector<TrajectoryPoint>& trajectory, double t);

// Draws the animation with gnuplot's gif terminal into `path`, atomically (drawn in a
// temporary folder, then written beside `path` and renamed into place); `timing` gets the
// frames drawn. Fails, naming the reason, when the options are invalid, the solution has no
// trajectory, or gnuplot is missing, exits non-zero or warns.
bool DrawAnimation(const std::string& path, const Solution& solution,
                   const AnimationOptions& options, AnimationTiming* timing, std::string* error);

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
