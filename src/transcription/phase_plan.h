// How the move is split into phases (issue 9). With "phases": "spatial" it is the paper's one
// spatial phase on GridOf(scenario). With "timed_ends" the grid still spans the whole travel,
// but its first and last few intervals (the least m with at least kEndShare of the travel) are
// given to two time phases, each on its own grid of discretization.time_intervals intervals in
// t with a free duration, and the spatial phase keeps the grid in between. Across both
// junctions the payload moves at dx_p >= min_junction_speed, so the spatial phase never sees
// dx_p = 0. A start.lift adds a vertical time phase before A, an end.lower one after C.
#pragma once

#include <string>
#include <vector>

#include "stsopt/scenario.h"
#include "transcription/time_stages.h"

namespace stsopt::transcription {

// The least share of the travel each time phase covers.
inline constexpr double kEndShare = 0.05;
// v_min as a share of the move's typical speed, length / transfer time (characteristic_scales.h):
// well below the speed the payload reaches over kEndShare of the travel, so it never binds at an
// optimum, and well above 0.
inline constexpr double kJunctionSpeedShare = 0.05;

// How far, as a share of its window's length, a time phase's x_p may leave the window. At rest the
// payload's acceleration starts at 0, and with degree >= 2 the state polynomials next to the rest
// node overshoot it by a fraction of a micrometre; a hard wall there (with dx_p >= 0, see
// TimeStateBounds) turns the optimum into a lift-first local one. Measured at alpha 0.5, N 30,
// d 2: objective 1.560 with both, 1.529 / 1.531 with either, 1.471 with neither. The window's one
// depth bound covers the slack too.
inline constexpr double kWindowSlack = 0.02;

// With timed ends the plan keeps this share of max(travel, rail height) above the stacks on top
// of limits.clearance (1 mm on paper): the optimum rides a stack, and its replay, which drifts by
// about 1e-5 of the move, would dip into it. Not with "spatial": the paper's setting is kept.
inline constexpr double kPlanMarginShare = 1e-3;

// The deepest the planned payload may hang over a stack of height s (Scenario::SafeDepthOver,
// less the timed ends' plan margin where s > 0).
double PlanSafeDepthOver(const Scenario& scenario, double stack_height);

// The limits the plan keeps: with timed ends limits.min_depth is raised by the same plan margin,
// since the fastest moves ride it and the drive replay would break it (paper, alpha 0.99 in a
// sweep: 0.5 mm). The rest points, fixed, need not keep it.
Limits PlanLimits(const Scenario& scenario);

struct PhasePlan {
  bool timed_ends = false;
  std::vector<double> spatial_grid;  // the spatial phase's grid
  TimeWindow lift_off, set_down;     // timed_ends: phase A's and C's windows
  // start.lift > 0 / end.lower > 0: a vertical time phase before A / after C (time_stages.h).
  bool hoist_lift = false, hoist_lower = false;
  TimeWindow lift, lower;
  // Why the scenario's windows cannot be timed (empty when they can): a rest point deeper than
  // the top of the highest stack in its window.
  std::string conflict;
};

PhasePlan PlanPhases(const Scenario& scenario);

// The least start.lift and end.lower (vertical_travel) with which PlanPhases finds no conflict:
// each rest point's depth less the safe depth over the highest stack in its time phase's window;
// 0 where the rest point is already above it, and both 0 without timed ends. `scenario` is in
// the solver's frame (SolverFrame::scenario()); a bay sizes each leg's lifts with it.
struct VerticalTravel {
  double lift = 0.0, lower = 0.0;
};
VerticalTravel LeastVerticalTravel(const Scenario& scenario);

}  // namespace stsopt::transcription
