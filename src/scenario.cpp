#include "stsopt/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "scenario_drives.h"
#include "scenario_storage.h"
#include "validation_messages.h"
#include "util/format.h"

namespace stsopt {

namespace {

using validation::ComputedNumber;
using validation::Fail;
using validation::FormatNumber;
using validation::Got;

std::string StackPath(size_t index) { return "stacks[" + std::to_string(index) + "]"; }

// The optional drive limits by their paths in a scenario file.
std::vector<std::pair<std::string, std::optional<double>>> DriveLimits(const Limits& limits) {
  return {{"limits.trolley_speed", limits.trolley_speed},
          {"limits.hoist_speed", limits.hoist_speed},
          {"limits.trolley_power", limits.trolley_power},
          {"limits.hoist_power", limits.hoist_power},
          {"limits.grid_power", limits.grid_power}};
}

std::string DriveLimitUnit(const std::string& path) {
  return path.find("speed") != std::string::npos ? "m/s" : "W";
}

// A rest point must be reachable: inside the free space below the rail and within the rope
// limits, since at rest the rope hangs straight down (rope length = depth).
bool CheckRestPoint(const Scenario& scenario, const RestPoint& point, const std::string& path,
                    std::string* error) {
  const std::string where = " at x = " + FormatNumber(point.x);
  const double max_depth = scenario.MaxDepthAt(point.x);
  if (point.depth > max_depth) {
    return Fail(error, path + ".depth: deeper than the stack top" + where + ": depth " +
                           FormatNumber(point.depth) + " > rail_height - stack height = " +
                           ComputedNumber(max_depth, point.depth));
  }
  if (point.depth < scenario.limits.min_depth) {
    return Fail(error, path + ".depth: shallower than limits.min_depth (" +
                           FormatNumber(point.depth) + " < " +
                           FormatNumber(scenario.limits.min_depth) + ")");
  }
  const Range& rope = scenario.limits.rope_length;
  if (point.depth < rope.min || point.depth > rope.max) {
    return Fail(error, "limits.rope_length: rope bounds exclude the " + path + " depth (" +
                           FormatNumber(point.depth) + " not in [" + FormatNumber(rope.min) +
                           ", " + FormatNumber(rope.max) +
                           "]; at rest the rope length equals the depth)");
  }
  return true;
}

// With a container the whole bottom face must clear the stacks at a rest point, where it is
// set down or picked up: no stack higher than rail_height - depth may meet
// [x - w/2, x + w/2] (closed, as everywhere: touching counts). CheckRestPoint has already
// ruled out such a stack under x itself, so each one lies wholly to one side.
bool CheckFootprintAtRest(const Scenario& scenario, const RestPoint& point,
                          const std::string& path, std::string* error) {
  if (!scenario.container.has_value()) return true;
  const double width = scenario.container->width, half_width = 0.5 * width;
  const double top = scenario.rail_height - point.depth;  // the highest stack it may stand over
  constexpr double kNone = std::numeric_limits<double>::infinity();
  double left = -kNone, right = kNone, highest = 0.0;
  int left_index = -1, right_index = -1, overlapped = -1;
  for (size_t i = 0; i < scenario.stacks.size(); ++i) {
    const Stack& stack = scenario.stacks[i];
    if (stack.height <= top) continue;
    if (stack.to < point.x && stack.to > left) left = stack.to, left_index = static_cast<int>(i);
    if (stack.from > point.x && stack.from < right)
      right = stack.from, right_index = static_cast<int>(i);
    // The same sums as FootprintStacks, so that both agree on a tie.
    if (point.x <= stack.to + half_width && point.x >= stack.from - half_width) {
      if (overlapped < 0 || stack.height > highest) highest = stack.height;
      if (overlapped < 0) overlapped = static_cast<int>(i);
    }
  }
  if (overlapped < 0) return true;
  if (right - left <= width) {
    return Fail(error, "container.width: " + FormatNumber(width) + " m does not fit the gap " +
                           "it must land in at " + path + ".x = " + FormatNumber(point.x) + ": " +
                           StackPath(left_index) + " and " + StackPath(right_index) +
                           ", higher than " + path + ".depth allows (rail_height - depth = " +
                           ComputedNumber(top) + "), leave [" + FormatNumber(left) + ", " +
                           FormatNumber(right) + "], " + ComputedNumber(right - left) + " m");
  }
  std::string move = "";
  if (left_index >= 0 && right_index >= 0) {
    move = ", or put " + path + ".x strictly between " + ComputedNumber(left + half_width) +
           " and " + ComputedNumber(right - half_width);
  } else if (left_index >= 0) {
    move = ", or put " + path + ".x above " + ComputedNumber(left + half_width);
  } else {
    move = ", or put " + path + ".x below " + ComputedNumber(right - half_width);
  }
  return Fail(error, path + ".depth: at " + path + ".x = " + FormatNumber(point.x) +
                         " the container's footprint [" + ComputedNumber(point.x - half_width) +
                         ", " + ComputedNumber(point.x + half_width) + "] overlaps " +
                         StackPath(overlapped) + " (height " +
                         FormatNumber(scenario.stacks[overlapped].height) + "), higher than depth " +
                         FormatNumber(point.depth) + " allows (rail_height - depth = " +
                         ComputedNumber(top) + "); rest at depth <= " +
                         ComputedNumber(scenario.rail_height - highest) + " there" + move);
}

// start.lift / end.lower: >= 0, on a time phase (the spatial coordinate cannot hold a vertical
// segment), and the rope, which hangs straight down through it, within its limits at the top.
bool CheckVerticalTravel(const Scenario& scenario, const RestPoint& point,
                         const std::string& path, const char* verb, std::string* error) {
  const double travel = point.vertical_travel;
  if (travel < 0) return Fail(error, path + ": must be >= 0 [m]" + Got(travel));
  if (travel == 0) return true;
  if (scenario.discretization.phases != kTimedEndsPhases) {
    return Fail(error, path + ": a vertical lift or lowering needs \"discretization\": "
                              "{\"phases\": \"timed_ends\"}; the spatial phase, with x_p as "
                              "its coordinate, cannot hold a vertical segment (phases is \"" +
                           scenario.discretization.phases + "\")");
  }
  const double top = point.MoveDepth();
  const std::string reach = ": " + FormatNumber(travel) + " m " + verb + " the payload from depth " +
                            FormatNumber(point.depth) + " to " + ComputedNumber(top);
  if (top < scenario.limits.min_depth) {
    return Fail(error, path + reach + ", above limits.min_depth = " +
                           FormatNumber(scenario.limits.min_depth) + " below the rail; at most " +
                           ComputedNumber(point.depth - scenario.limits.min_depth) + " m");
  }
  if (top < scenario.limits.rope_length.min) {
    return Fail(error, path + reach + ", shorter than limits.rope_length[0] = " +
                           FormatNumber(scenario.limits.rope_length.min) +
                           " (the rope hangs straight down); at most " +
                           ComputedNumber(point.depth - scenario.limits.rope_length.min) + " m");
  }
  return true;
}

}  // namespace

bool Scenario::IsValid(std::string* error) const {
  // Before anything that walks the stacks: a huge list is refused, not checked one by one.
  if (stacks.size() > static_cast<size_t>(kMaxStacks)) {
    return Fail(error, "stacks: at most " + std::to_string(kMaxStacks) +
                           " stacks (a real bay has about 40; got " +
                           std::to_string(stacks.size()) + ")");
  }
  // Finiteness first: every comparison below is meaningless on NaN.
  std::vector<std::pair<std::string, double>> numbers = {
      {"crane.trolley_mass", crane.trolley_mass},
      {"crane.payload_mass", crane.payload_mass},
      {"crane.gravity", crane.gravity},
      {"regeneration.trolley", regeneration.trolley},
      {"regeneration.hoist", regeneration.hoist},
      {"rail_height", rail_height},
      {"start.x", start.x},
      {"start.depth", start.depth},
      {"end.x", end.x},
      {"end.depth", end.depth},
      {"start.lift", start.vertical_travel},
      {"end.lower", end.vertical_travel},
      {"limits.min_depth", limits.min_depth},
      {"limits.rope_length[0]", limits.rope_length.min},
      {"limits.rope_length[1]", limits.rope_length.max},
      {"limits.sway_angle", limits.sway_angle},
      {"limits.trolley_force[0]", limits.trolley_force.min},
      {"limits.trolley_force[1]", limits.trolley_force.max},
      {"limits.hoist_force[0]", limits.hoist_force.min},
      {"limits.hoist_force[1]", limits.hoist_force.max},
      {"limits.clearance", limits.clearance},
      {"discretization.grading", discretization.grading},
      {"alpha", alpha},
      {"objective.time_scale", objective.time_scale},
      {"objective.energy_scale", objective.energy_scale},
      {"drives.speed_loop_bandwidth", drives.speed_loop_bandwidth},
  };
  for (const auto& [path, limit] : DriveLimits(limits)) {
    if (limit.has_value()) numbers.emplace_back(path, *limit);
  }
  if (container.has_value()) {
    numbers.emplace_back("container.width", container->width);
    numbers.emplace_back("container.height", container->height);
  }
  for (size_t i = 0; i < stacks.size(); ++i) {
    numbers.emplace_back(StackPath(i) + ".from", stacks[i].from);
    numbers.emplace_back(StackPath(i) + ".to", stacks[i].to);
    numbers.emplace_back(StackPath(i) + ".height", stacks[i].height);
  }
  for (const auto& [path, value] : numbers) {
    if (!std::isfinite(value)) return Fail(error, path + ": must be a finite number" + Got(value));
  }

  if (!(crane.trolley_mass > 0)) {
    return Fail(error, "crane.trolley_mass: must be > 0" + Got(crane.trolley_mass));
  }
  if (!(crane.payload_mass > 0)) {
    return Fail(error, "crane.payload_mass: must be > 0" + Got(crane.payload_mass));
  }
  if (!(crane.gravity > 0)) return Fail(error, "crane.gravity: must be > 0" + Got(crane.gravity));
  const std::pair<const char*, double> gammas[] = {{"regeneration.trolley", regeneration.trolley},
                                                    {"regeneration.hoist", regeneration.hoist}};
  for (const auto& [path, gamma] : gammas) {
    if (gamma < 0 || gamma > 1) {
      return Fail(error, std::string(path) + ": must be in [0, 1]" + Got(gamma));
    }
  }
  if (alpha == 0) {
    return Fail(error, "alpha: must be in (0, 1]; at alpha = 0 only energy counts and moving "
                       "slower is always cheaper, so there is no optimum (got 0)");
  }
  if (alpha < 0 || alpha > 1) return Fail(error, "alpha: must be in (0, 1]" + Got(alpha));
  if (!(objective.time_scale > 0)) {
    return Fail(error, "objective.time_scale: must be > 0 [s]" + Got(objective.time_scale));
  }
  if (!(objective.energy_scale > 0)) {
    return Fail(error, "objective.energy_scale: must be > 0 [J]" + Got(objective.energy_scale));
  }
  if (drives.speed_loop_bandwidth < 0) {
    return Fail(error, "drives.speed_loop_bandwidth: must be >= 0 [rad/s] (0: no speed loops)" +
                           Got(drives.speed_loop_bandwidth));
  }
  if (!DriveModelIsValid(*this, error) || !StorageIsValid(*this, error)) return false;

  if (discretization.intervals < 2 || discretization.intervals > kMaxIntervals) {
    return Fail(error, "discretization.intervals: must be in 2.." + std::to_string(kMaxIntervals) +
                           " (got " + std::to_string(discretization.intervals) + ")");
  }
  if (discretization.degree < 1 || discretization.degree > kMaxDegree) {
    return Fail(error, "discretization.degree: must be in 1.." + std::to_string(kMaxDegree) +
                           " (got " + std::to_string(discretization.degree) + ")");
  }
  if (discretization.aux_degree < 0 || discretization.aux_degree > kMaxAuxDegree) {
    return Fail(error, "discretization.aux_degree: must be in 0.." +
                           std::to_string(kMaxAuxDegree) + " (got " +
                           std::to_string(discretization.aux_degree) + ")");
  }

  if (discretization.grid != kUniformGrid && discretization.grid != kGradedGrid) {
    return Fail(error, "discretization.grid: unknown grid \"" + discretization.grid +
                           "\" (expected \"uniform\" or \"graded\")");
  }
  if (discretization.grading < 0 || discretization.grading > 1) {
    return Fail(error, "discretization.grading: must be in [0, 1] (0 uniform, 1 full cosine)" +
                           Got(discretization.grading));
  }

  if (discretization.phases != kTimedEndsPhases && discretization.phases != kSpatialPhases) {
    return Fail(error, "discretization.phases: unknown phases \"" + discretization.phases +
                           "\" (expected \"timed_ends\" or \"spatial\")");
  }
  if (discretization.time_intervals < 1 || discretization.time_intervals > kMaxTimeIntervals) {
    return Fail(error, "discretization.time_intervals: must be in 1.." +
                           std::to_string(kMaxTimeIntervals) + " (got " +
                           std::to_string(discretization.time_intervals) + ")");
  }
  if (discretization.max_interval_periods &&
      !(*discretization.max_interval_periods > 0 &&
        *discretization.max_interval_periods <= kMaxIntervalPeriods)) {
    return Fail(error, util::Format("discretization.max_interval_periods: must be in (0, %g] "
                                    "sway periods (more would let through plans the "
                                    "verification refuses as under-resolved)",
                                    kMaxIntervalPeriods) +
                           Got(*discretization.max_interval_periods));
  }
  if (discretization.phases == kTimedEndsPhases && discretization.intervals < 4) {
    return Fail(error, "discretization.intervals: must be >= 4 with \"phases\": \"timed_ends\" "
                       "(a time phase at each end and the spatial phase between; got " +
                           std::to_string(discretization.intervals) + ")");
  }

  if (!(rail_height > 0)) return Fail(error, "rail_height: must be > 0" + Got(rail_height));
  if (container.has_value()) {
    if (!(container->width > 0)) {
      return Fail(error, "container.width: must be > 0 [m]" + Got(container->width));
    }
    if (!(container->height > 0)) {
      return Fail(error, "container.height: must be > 0 [m]" + Got(container->height));
    }
  }
  // Either way: end.x < start.x is a loading move (quay to ship).
  if (start.x == end.x) {
    return Fail(error, "end.x: must differ from start.x, the payload has to travel (got both " +
                           FormatNumber(start.x) + ")");
  }
  // Stacks beyond the travel matter only under the container's footprint at a rest point.
  const double reach = container.has_value() ? 0.5 * container->width : 0.0;
  const double travel_from = std::min(start.x, end.x) - reach;
  const double travel_to = std::max(start.x, end.x) + reach;
  const std::string travel =
      reach > 0 ? "the travel between start.x and end.x widened by half the container's width"
                : "the travel between start.x and end.x";

  for (size_t i = 0; i < stacks.size(); ++i) {
    const Stack& stack = stacks[i];
    const std::string path = StackPath(i);
    if (!(stack.from < stack.to)) {
      return Fail(error, path + ".to: must be > from (got from = " + FormatNumber(stack.from) +
                             ", to = " + FormatNumber(stack.to) + ")");
    }
    if (stack.height < 0) return Fail(error, path + ".height: must be >= 0" + Got(stack.height));
    if (stack.from < travel_from || stack.to > travel_to) {
      return Fail(error, path + ": [" + FormatNumber(stack.from) + ", " + FormatNumber(stack.to) +
                             "] is outside " + travel + ", [" +
                             ComputedNumber(travel_from, stack.from) + ", " + ComputedNumber(travel_to, stack.to) + "]");
    }
    if (i > 0) {
      const Stack& previous = stacks[i - 1];
      if (stack.from < previous.from) {
        return Fail(error, path + ".from: stacks must be sorted by from (" +
                               FormatNumber(stack.from) + " comes after " +
                               FormatNumber(previous.from) + ")");
      }
      // Touching edges are fine: there StackHeightAt takes the higher stack.
      if (stack.from < previous.to) {
        return Fail(error, path + ": overlaps " + StackPath(i - 1) + " (from " +
                               FormatNumber(stack.from) + " < previous to " +
                               FormatNumber(previous.to) + ")");
      }
    }
  }

  if (limits.min_depth < 0) {
    return Fail(error, "limits.min_depth: must be >= 0" + Got(limits.min_depth));
  }
  if (limits.clearance < 0) {
    return Fail(error, "limits.clearance: must be >= 0" + Got(limits.clearance));
  }
  // The sway equation divides by the rope length, so l must stay away from 0 (the NLP's bound
  // on l is this minimum).
  if (!(limits.rope_length.min > 0)) {
    return Fail(error, "limits.rope_length: min must be > 0, the sway dynamics divide by the "
                       "rope length" + Got(limits.rope_length.min));
  }
  if (limits.rope_length.min > limits.rope_length.max) {
    return Fail(error, "limits.rope_length: min must be <= max (got [" +
                           FormatNumber(limits.rope_length.min) + ", " +
                           FormatNumber(limits.rope_length.max) + "])");
  }
  if (!(limits.sway_angle > 0)) {
    return Fail(error, "limits.sway_angle: must be > 0" + Got(limits.sway_angle));
  }
  const std::pair<const char*, Range> force_ranges[] = {
      {"limits.trolley_force", limits.trolley_force}, {"limits.hoist_force", limits.hoist_force}};
  for (const auto& [path, range] : force_ranges) {
    if (!(range.min < range.max)) {
      return Fail(error, std::string(path) + ": empty range, min must be < max (got [" +
                             FormatNumber(range.min) + ", " + FormatNumber(range.max) + "])");
    }
  }
  // Limits that no move can keep. The payload hangs still at both rest points, which takes
  // F_H = m2 g; it must also accelerate sideways, and F_H cos(theta) = m2 g - m2 ddy_p then
  // needs F_H > m2 g whenever it swings without falling. Trolley and payload start and end at
  // rest, so the horizontal momentum that only F_T changes must rise and fall again: F_T must
  // take both signs.
  const double weight = crane.payload_mass * crane.gravity;
  if (!(limits.hoist_force.min <= weight && weight < limits.hoist_force.max)) {
    return Fail(error, "limits.hoist_force: [" + FormatNumber(limits.hoist_force.min) + ", " +
                           FormatNumber(limits.hoist_force.max) +
                           "] N cannot hold and lift the payload, whose weight m2 g is " +
                           ComputedNumber(weight) + " N: need min <= m2 g < max");
  }
  if (!(limits.trolley_force.min < 0.0 && limits.trolley_force.max > 0.0)) {
    return Fail(error, "limits.trolley_force: [" + FormatNumber(limits.trolley_force.min) +
                           ", " + FormatNumber(limits.trolley_force.max) +
                           "] N cannot start and stop the trolley: need min < 0 < max");
  }

  // Each drive limit leaves a move possible, however slow, as long as it is > 0: the rest
  // points need no speed and no power (holding the payload still takes none), and every speed
  // and power of a move shrinks when it is done more slowly.
  for (const auto& [path, limit] : DriveLimits(limits)) {
    if (limit.has_value() && !(*limit > 0)) {
      return Fail(error, path + ": must be > 0 [" + DriveLimitUnit(path) + "]" + Got(*limit));
    }
  }
  if (!GridPowerLeavesAMove(*this, error)) return false;

  if (container.has_value()) {
    // The payload point is the bottom face: at limits.min_depth the top is `height` higher.
    if (container->height > limits.min_depth) {
      return Fail(error, "container.height: " + FormatNumber(container->height) +
                             " m is more than limits.min_depth = " +
                             FormatNumber(limits.min_depth) +
                             ", the top of the container would rise above the trolley rail "
                             "(depths are those of its bottom face)");
    }
  }

  if (!CheckRestPoint(*this, start, "start", error)) return false;
  if (!CheckRestPoint(*this, end, "end", error)) return false;
  if (!CheckVerticalTravel(*this, start, "start.lift", "lifts", error)) return false;
  if (!CheckVerticalTravel(*this, end, "end.lower", "lowers", error)) return false;
  if (!CheckFootprintAtRest(*this, start, "start", error)) return false;
  if (!CheckFootprintAtRest(*this, end, "end", error)) return false;

  // A stack reaching up to within min_depth of the rail leaves no depth the payload may pass at;
  // the safety margin above it must leave some too.
  for (size_t i = 0; i < stacks.size(); ++i) {
    const double room = rail_height - stacks[i].height;
    if (room < limits.min_depth) {
      return Fail(error, StackPath(i) + ".height: the payload cannot pass over it: " +
                             "rail_height - height = " + ComputedNumber(room, limits.min_depth) +
                             " is less than limits.min_depth = " + FormatNumber(limits.min_depth));
    }
    const double safe_room = SafeDepthOver(stacks[i].height);
    if (safe_room < limits.min_depth) {
      return Fail(error, "limits.clearance: leaves the payload no depth to pass over " +
                             StackPath(i) + ": rail_height - height - clearance = " +
                             ComputedNumber(safe_room, limits.min_depth) + " is less than limits.min_depth = " +
                             FormatNumber(limits.min_depth));
    }
  }
  return true;
}

double Scenario::StackHeightAt(double x) const {
  // Stacks are closed intervals, so on a shared edge both match and the higher one wins.
  double height = 0.0;
  bool found = false;
  for (const Stack& stack : stacks) {
    if (x >= stack.from && x <= stack.to) {
      height = found ? std::max(height, stack.height) : stack.height;
      found = true;
    }
  }
  return height;
}

double AlphaForPrices(const ObjectiveScales& scales, double price_per_second,
                      double price_per_joule) {
  const double time_weight = price_per_second * scales.time_scale;
  return time_weight / (time_weight + price_per_joule * scales.energy_scale);
}

Discretization DefaultDiscretization(const std::string& phases) {
  Discretization discretization;
  discretization.phases = phases;
  if (phases == kSpatialPhases) {
    discretization.intervals = 100;
    discretization.degree = 1;
  }
  return discretization;
}

void SwitchPhases(Discretization* discretization, const std::string& phases) {
  if (phases != discretization->phases) *discretization = DefaultDiscretization(phases);
}

std::string DiscretizationLabel(const Discretization& d) {
  const std::string phases =
      d.phases == kTimedEndsPhases
          ? util::Format("timed ends (%d time intervals per end)", d.time_intervals)
          : std::string(d.phases == kSpatialPhases ? "spatial phase" : d.phases);
  const std::string grid = d.grid == kGradedGrid
                               ? util::Format("graded grid (grading %.3g)", d.grading)
                               : d.grid + " grid";
  const std::string bound =
      d.max_interval_periods
          ? util::Format(", intervals <= %.3g sway periods", *d.max_interval_periods)
          : "";
  return util::Format("%s, N %d, degree %d, aux_degree %d, %s%s", phases.c_str(), d.intervals,
                      d.degree, d.aux_degree, grid.c_str(), bound.c_str());
}

Scenario PaperScenario(const std::string& phases) {
  Scenario s;
  s.name = "paper";
  s.discretization = DefaultDiscretization(phases);
  s.stacks = {{0.0, 0.1, 0.30}, {0.1, 0.3, 0.35}, {0.3, 0.5, 0.40},
              {0.5, 0.7, 0.50}, {0.7, 0.9, 0.55}, {0.9, 1.0, 0.30}};
  return s;
}

}  // namespace stsopt
