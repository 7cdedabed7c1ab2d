// What to try when the drive replay does not bear a plan out. Each suggestion is one that
// was seen to work (README, Verification: what to do when it is not verified):
// - a margin limits.clearance lifts the replay's worst point by about the margin or more
//   (paper, N 100: -1.8 mm with none, +0.2 mm with 2 mm, +3.2 mm with 5 mm; N 20: -7.8 mm,
//   +17.5 mm with 20 mm), so twice the depth, made round, is suggested;
// - the full cosine grid follows the rest points (paper, N 100: -1.8 mm to -0.05 mm, end
//   speed 40 to 6 mm/s; verified with a 1 mm margin; N 20: -0.4 mm with 1 mm, verified with
//   2 mm), so it is suggested with a quarter of the depth, at least 1/1000 of the rail height;
// - on that grid more intervals take the end speed down further (N 100 to 200: 7.6 to 2.5 mm/s).
#include "not_verified_advice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "stsopt/objective_advice.h"

namespace stsopt::cli {
namespace {

// The smallest of 1, 2, 5 times a power of ten that is >= value (> 0).
double NiceAbove(double value) {
  const double power = std::pow(10.0, std::floor(std::log10(value)));
  for (double step : {1.0, 2.0, 5.0, 10.0})
    if (step * power >= value * (1 - 1e-12)) return step * power;
  return 10.0 * power;
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// "1.8 mm", "4 cm": lengths as people say them at the scenario's scale.
std::string Length(double metres) {
  char text[32];
  if (std::fabs(metres) >= 1.0) {
    std::snprintf(text, sizeof(text), "%.3g m", metres);
  } else if (std::fabs(metres) >= 0.01) {
    std::snprintf(text, sizeof(text), "%.3g cm", 100 * metres);
  } else {
    std::snprintf(text, sizeof(text), "%.2g mm", 1e3 * metres);
  }
  return text;
}

bool OnFullCosineGrid(const Discretization& d) {
  return d.grid == kGradedGrid && d.grading == 1.0;
}

// The margin is only possible where it leaves a corridor above every stack.
bool MarginFits(const Scenario& scenario, double clearance) {
  Scenario with_margin = scenario;
  with_margin.limits.clearance = clearance;
  std::string ignored;
  return with_margin.IsValid(&ignored);
}

// The discretization spelled out, so that a suggestion solves what was solved, whatever the
// scenario file or the earlier options said; `grid` replaces the grid when given.
std::string DiscretizationOptions(const Discretization& d, int intervals,
                                  const std::string& grid = "") {
  std::string options = " --phases " + d.phases + " --intervals " + std::to_string(intervals) +
                        " --degree " + std::to_string(d.degree);
  if (d.phases == kTimedEndsPhases)
    options += " --time-intervals " + std::to_string(d.time_intervals);
  if (d.aux_degree != 1) options += " --aux-degree " + std::to_string(d.aux_degree);
  if (!grid.empty()) return options + " " + grid;
  options += " --grid " + d.grid;
  if (d.grid == kGradedGrid) options += " --grading " + Number(d.grading);
  return options;
}

struct Advice {
  std::string text;
  void Say(const std::string& words) { text += PrefixedLines(words); }
  void Run(const std::string& command) { text += "stsopt:   " + command + "\n"; }
};

// An interval longer than a sway period: no margin helps, the plan itself must change. Without
// an `objective` block at crane scale the move is slow (minutes: the 40 t case at alpha 0.1 took
// 5693 s, 387 periods in one interval at N 100), and more intervals would be thousands, so the
// block comes first; otherwise enough intervals for half a period each, the worst interval taken
// to shrink with the grid.
void UnderResolvedAdvice(const Scenario& scenario, const Verification& v,
                         const std::string& rerun, Advice* advice) {
  const PlanResolution& r = v.resolution;
  const Discretization& d = scenario.discretization;
  char head[160];
  std::snprintf(head, sizeof(head), "next step: interval %d of the plan lasts %.4g s, %.3g periods "
                "of the sway (%.3g s at a %s rope):", r.interval, r.duration, r.periods(),
                r.period, Length(r.rope).c_str());
  advice->Say(std::string(head) + " the collocation does not follow the crane there, so neither "
              "the path nor the energy is what the crane does, and no margin helps.");
  if (!ObjectiveScaleWarning(scenario, "").empty()) {
    advice->Say("The scenario has no `objective` block, so alpha weighs 1 J as much as 1 s, "
                "and at this scale the optimum is a slow move. Give it the scales of its own "
                "move, then choose alpha with `stsopt alpha` from the prices of a crane hour "
                "and a kWh:");
    advice->Run(ObjectiveBlockFor(scenario));
  }
  const int wanted = static_cast<int>(
      NiceAbove(d.intervals * std::ceil(2.0 * r.periods() / kMaxPeriodsPerInterval)));
  constexpr int kMostIntervalsSuggested = 2000;
  if (wanted <= kMostIntervalsSuggested) {
    advice->Say("More intervals, so that each lasts at most half a period:");
    advice->Run(rerun + DiscretizationOptions(d, wanted));
  } else {
    advice->Say("More intervals would take about " + std::to_string(wanted) + " for this move, "
                "more than is practical: make the move shorter (the objective's scales, a "
                "larger alpha).");
  }
}

}  // namespace

std::string NotVerifiedAdvice(const Scenario& scenario, const Verification& v,
                              const std::string& rerun) {
  Advice advice;
  const ReplayMeasures& m = v.drive.measures;
  const Discretization& d = scenario.discretization;
  // A few mm at lab scale, a few cm at crane scale: 1/1000 of the rail height, made round.
  const double small_margin = NiceAbove(1e-3 * scenario.rail_height);
  const double clearance = scenario.limits.clearance;
  const std::string same = DiscretizationOptions(d, d.intervals);
  const std::string finer = DiscretizationOptions(d, d.intervals, "--grid graded --grading 1");
  const std::string more_intervals = DiscretizationOptions(d, 2 * d.intervals);

  if (v.resolution.interval >= 0 && !v.resolution.resolved()) {
    UnderResolvedAdvice(scenario, v, rerun, &advice);
    return advice.text;
  }
  if (!m.replayed) {
    advice.Say("next step: the drive replay could not be run to the end, so nothing says what "
               "the crane does with this plan. We have not seen a margin or a grid fix that: "
               "look at the plan's figures, and keep the plan only after a replay that runs "
               "(stsopt verify DIR replays a written solution again).");
    return advice.text;
  }
  // Into the stack at a rest point, where the container is set down on it: an end (or start)
  // error, which no margin helps, since the margin ramps out toward the rest points
  // (megamax-load, N 40: 0.30 m deep at the end without a margin, 0.35 m with 1.5 m). The
  // half-graded grid with at least 100 intervals fixed it (N 100: uniform 97 mm deep, graded
  // 0.5 verified; N 40 graded 0.5: 0.13 m); the full cosine grid did not converge there
  // (N 40 and N 100, from the cold start).
  const double first_interval = std::fabs(scenario.end.x - scenario.start.x) / d.intervals;
  const bool at_rest_point = std::fabs(m.clearance_x - scenario.end.x) <= first_interval ||
                             std::fabs(m.clearance_x - scenario.start.x) <= first_interval;
  if (m.hits_stack && at_rest_point) {
    advice.Say("next step: the drive replay sets the container down " + Length(-m.clearance) +
               " into the stack at the rest point: the move ends off the plan (end speed " +
               Number(std::round(1e3 * std::fabs(m.end_speed_error))) + " mm/s, depth " +
               Length(m.end_depth_error) + " off). A margin does not reach the rest points; "
               "a grid graded toward them, fine enough, does:");
    const bool half_graded = d.grid == kGradedGrid && d.grading >= 0.5;
    const int intervals = half_graded ? 2 * d.intervals : std::max(d.intervals, 100);
    const std::string grading = Number(half_graded ? d.grading : 0.5);
    advice.Run(rerun +
               DiscretizationOptions(d, intervals, "--grid graded --grading " + grading));
  } else if (m.hits_stack) {
    const double depth = -m.clearance;
    const double margin = clearance + NiceAbove(std::max(2 * depth, small_margin));
    advice.Say("next step: the drive replay goes " + Length(depth) + " into a stack. A margin "
               "above the stacks (--clearance, or limits.clearance in the scenario) lifts the "
               "replay's worst point by about the margin:");
    if (MarginFits(scenario, margin)) {
      advice.Run(rerun + same + " --clearance " + Number(margin));
    } else {
      advice.Say("  (a margin of " + Length(margin) + " leaves no corridor above the highest "
                 "stack here, so try the grid below)");
    }
    const double grid_margin = clearance + NiceAbove(std::max(depth / 4, small_margin));
    if (!OnFullCosineGrid(d)) {
      advice.Say("or a grid graded toward the rest points, which the replay follows more "
                 "closely (it also ends the move nearer rest), with a smaller margin:");
      advice.Run(rerun + finer + " --clearance " + Number(grid_margin));
    } else {
      advice.Say("or more intervals, which the replay follows more closely:");
      advice.Run(rerun + more_intervals + " --clearance " + Number(grid_margin));
    }
  } else if (!v.drive.keeps_limits) {
    advice.Say("next step: the drive replay strays beyond the rope or depth limits; a grid "
               "graded toward the rest points keeps it closer to the plan:");
    advice.Run(rerun + (OnFullCosineGrid(d) ? more_intervals : finer));
  } else {
    advice.Say("next step: carried out by the drives, the plan costs " +
               Number(std::round(1e3 * v.objective_gap) / 10) + " % of its objective more or "
               "less than it says: the drives correct what the discretization misses. A grid "
               "that follows the crane more closely narrows that:");
    advice.Run(rerun + (OnFullCosineGrid(d) ? more_intervals : finer));
  }
  return advice.text;
}

}  // namespace stsopt::cli
