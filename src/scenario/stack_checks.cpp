// The rail, the container's size, the travel and the stacks along it, and that the payload can
// pass over every stack.
#include <algorithm>
#include <string>

#include "checks.h"
#include "validation_messages.h"

namespace stsopt::scenario_checks {

using validation::ComputedNumber;
using validation::Fail;
using validation::FormatNumber;
using validation::Got;

bool TravelAndStacksAreValid(const Scenario& s, std::string* error) {
  if (!(s.rail_height > 0)) return Fail(error, "rail_height: must be > 0" + Got(s.rail_height));
  if (s.container.has_value()) {
    if (!(s.container->width > 0)) {
      return Fail(error, "container.width: must be > 0 [m]" + Got(s.container->width));
    }
    if (!(s.container->height > 0)) {
      return Fail(error, "container.height: must be > 0 [m]" + Got(s.container->height));
    }
  }
  // Either way: end.x < start.x is a loading move (quay to ship).
  if (s.start.x == s.end.x) {
    return Fail(error, "end.x: must differ from start.x, the payload has to travel (got both " +
                           FormatNumber(s.start.x) + ")");
  }
  // Stacks beyond the travel matter only under the container's footprint at a rest point.
  const double reach = s.container.has_value() ? 0.5 * s.container->width : 0.0;
  const double travel_from = std::min(s.start.x, s.end.x) - reach;
  const double travel_to = std::max(s.start.x, s.end.x) + reach;
  const std::string travel =
      reach > 0 ? "the travel between start.x and end.x widened by half the container's width"
                : "the travel between start.x and end.x";

  for (size_t i = 0; i < s.stacks.size(); ++i) {
    const Stack& stack = s.stacks[i];
    const std::string path = StackPath(i);
    if (!(stack.from < stack.to)) {
      return Fail(error, path + ".to: must be > from (got from = " + FormatNumber(stack.from) +
                             ", to = " + FormatNumber(stack.to) + ")");
    }
    if (stack.height < 0) return Fail(error, path + ".height: must be >= 0" + Got(stack.height));
    if (stack.from < travel_from || stack.to > travel_to) {
      return Fail(error, path + ": [" + FormatNumber(stack.from) + ", " + FormatNumber(stack.to) +
                             "] is outside " + travel + ", [" +
                             ComputedNumber(travel_from, stack.from) + ", " +
                             ComputedNumber(travel_to, stack.to) + "]");
    }
    if (i > 0) {
      const Stack& previous = s.stacks[i - 1];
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
  return true;
}

bool StacksLeaveAPassage(const Scenario& s, std::string* error) {
  // A stack reaching up to within min_depth of the rail leaves no depth the payload may pass at;
  // the safety margin above it must leave some too.
  for (size_t i = 0; i < s.stacks.size(); ++i) {
    const double room = s.rail_height - s.stacks[i].height;
    if (room < s.limits.min_depth) {
      return Fail(error,
                  StackPath(i) + ".height: the payload cannot pass over it: " +
                      "rail_height - height = " + ComputedNumber(room, s.limits.min_depth) +
                      " is less than limits.min_depth = " + FormatNumber(s.limits.min_depth));
    }
    const double safe_room = s.SafeDepthOver(s.stacks[i].height);
    if (safe_room < s.limits.min_depth) {
      return Fail(error,
                  "limits.clearance: leaves the payload no depth to pass over " + StackPath(i) +
                      ": rail_height - height - clearance = " +
                      ComputedNumber(safe_room, s.limits.min_depth) +
                      " is less than limits.min_depth = " + FormatNumber(s.limits.min_depth));
    }
  }
  return true;
}

}  // namespace stsopt::scenario_checks
