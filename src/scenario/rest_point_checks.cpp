// The rest points: reachable, their footprint clear, the vertical lift and lowering possible.
#include <limits>
#include <string>

#include "checks.h"
#include "validation_messages.h"

namespace stsopt::scenario_checks {

using validation::ComputedNumber;
using validation::Fail;
using validation::FormatNumber;
using validation::Got;

namespace {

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
                           FormatNumber(point.depth) + " not in [" + FormatNumber(rope.min) + ", " +
                           FormatNumber(rope.max) + "]; at rest the rope length equals the depth)");
  }
  return true;
}

// With a container the whole bottom face must clear the stacks at a rest point, where it is
// set down or picked up: no stack higher than rail_height - depth may meet
// [x - w/2, x + w/2] (closed, as everywhere: touching counts). CheckRestPoint has already
// ruled out such a stack under x itself, so each one lies wholly to one side.
bool CheckFootprintAtRest(const Scenario& scenario, const RestPoint& point, const std::string& path,
                          std::string* error) {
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
  return Fail(error,
              path + ".depth: at " + path + ".x = " + FormatNumber(point.x) +
                  " the container's footprint [" + ComputedNumber(point.x - half_width) + ", " +
                  ComputedNumber(point.x + half_width) + "] overlaps " + StackPath(overlapped) +
                  " (height " + FormatNumber(scenario.stacks[overlapped].height) +
                  "), higher than depth " + FormatNumber(point.depth) +
                  " allows (rail_height - depth = " + ComputedNumber(top) + "); rest at depth <= " +
                  ComputedNumber(scenario.rail_height - highest) + " there" + move);
}

// start.lift / end.lower: >= 0, on a time phase (the spatial coordinate cannot hold a vertical
// segment), and the rope, which hangs straight down through it, within its limits at the top.
bool CheckVerticalTravel(const Scenario& scenario, const RestPoint& point, const std::string& path,
                         const char* verb, std::string* error) {
  const double travel = point.vertical_travel;
  if (travel < 0) return Fail(error, path + ": must be >= 0 [m]" + Got(travel));
  if (travel == 0) return true;
  if (scenario.discretization.phases != kTimedEndsPhases) {
    return Fail(error, path +
                           ": a vertical lift or lowering needs \"discretization\": "
                           "{\"phases\": \"timed_ends\"}; the spatial phase, with x_p as "
                           "its coordinate, cannot hold a vertical segment (phases is \"" +
                           scenario.discretization.phases + "\")");
  }
  const double top = point.MoveDepth();
  const std::string reach = ": " + FormatNumber(travel) + " m " + verb +
                            " the payload from depth " + FormatNumber(point.depth) + " to " +
                            ComputedNumber(top);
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

bool RestPointsAreValid(const Scenario& s, std::string* error) {
  if (!CheckRestPoint(s, s.start, "start", error)) return false;
  if (!CheckRestPoint(s, s.end, "end", error)) return false;
  if (!CheckVerticalTravel(s, s.start, "start.lift", "lifts", error)) return false;
  if (!CheckVerticalTravel(s, s.end, "end.lower", "lowers", error)) return false;
  if (!CheckFootprintAtRest(s, s.start, "start", error)) return false;
  if (!CheckFootprintAtRest(s, s.end, "end", error)) return false;
  return true;
}

}  // namespace stsopt::scenario_checks
