// The limits: depths, rope, sway, forces that can hold and move the payload, the drive limits.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "checks.h"
#include "scenario/drive_checks.h"
#include "validation_messages.h"

namespace stsopt::scenario_checks {

using validation::ComputedNumber;
using validation::Fail;
using validation::FormatNumber;
using validation::Got;

std::vector<std::pair<std::string, std::optional<double>>> DriveLimits(const Limits& limits) {
  return {{"limits.trolley_speed", limits.trolley_speed},
          {"limits.hoist_speed", limits.hoist_speed},
          {"limits.trolley_power", limits.trolley_power},
          {"limits.hoist_power", limits.hoist_power},
          {"limits.grid_power", limits.grid_power}};
}

namespace {

std::string DriveLimitUnit(const std::string& path) {
  return path.find("speed") != std::string::npos ? "m/s" : "W";
}

}  // namespace

bool LimitsAreValid(const Scenario& s, std::string* error) {
  if (s.limits.min_depth < 0) {
    return Fail(error, "limits.min_depth: must be >= 0" + Got(s.limits.min_depth));
  }
  if (s.limits.clearance < 0) {
    return Fail(error, "limits.clearance: must be >= 0" + Got(s.limits.clearance));
  }
  // The sway equation divides by the rope length, so l must stay away from 0 (the NLP's bound
  // on l is this minimum).
  if (!(s.limits.rope_length.min > 0)) {
    return Fail(error,
                "limits.rope_length: min must be > 0, the sway dynamics divide by the "
                "rope length" +
                    Got(s.limits.rope_length.min));
  }
  if (s.limits.rope_length.min > s.limits.rope_length.max) {
    return Fail(error, "limits.rope_length: min must be <= max (got [" +
                           FormatNumber(s.limits.rope_length.min) + ", " +
                           FormatNumber(s.limits.rope_length.max) + "])");
  }
  if (!(s.limits.sway_angle > 0)) {
    return Fail(error, "limits.sway_angle: must be > 0" + Got(s.limits.sway_angle));
  }
  const std::pair<const char*, Range> force_ranges[] = {
      {"limits.trolley_force", s.limits.trolley_force},
      {"limits.hoist_force", s.limits.hoist_force}};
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
  const double weight = s.crane.payload_mass * s.crane.gravity;
  if (!(s.limits.hoist_force.min <= weight && weight < s.limits.hoist_force.max)) {
    return Fail(error, "limits.hoist_force: [" + FormatNumber(s.limits.hoist_force.min) + ", " +
                           FormatNumber(s.limits.hoist_force.max) +
                           "] N cannot hold and lift the payload, whose weight m2 g is " +
                           ComputedNumber(weight) + " N: need min <= m2 g < max");
  }
  if (!(s.limits.trolley_force.min < 0.0 && s.limits.trolley_force.max > 0.0)) {
    return Fail(error, "limits.trolley_force: [" + FormatNumber(s.limits.trolley_force.min) + ", " +
                           FormatNumber(s.limits.trolley_force.max) +
                           "] N cannot start and stop the trolley: need min < 0 < max");
  }

  // Each drive limit leaves a move possible, however slow, as long as it is > 0: the rest
  // points need no speed and no power (holding the payload still takes none), and every speed
  // and power of a move shrinks when it is done more slowly.
  for (const auto& [path, limit] : DriveLimits(s.limits)) {
    if (limit.has_value() && !(*limit > 0)) {
      return Fail(error, path + ": must be > 0 [" + DriveLimitUnit(path) + "]" + Got(*limit));
    }
  }
  if (!GridPowerLeavesAMove(s, error)) return false;

  if (s.container.has_value()) {
    // The payload point is the bottom face: at limits.min_depth the top is `height` higher.
    if (s.container->height > s.limits.min_depth) {
      return Fail(error,
                  "container.height: " + FormatNumber(s.container->height) +
                      " m is more than limits.min_depth = " + FormatNumber(s.limits.min_depth) +
                      ", the top of the container would rise above the trolley rail "
                      "(depths are those of its bottom face)");
    }
  }
  return true;
}

}  // namespace stsopt::scenario_checks
