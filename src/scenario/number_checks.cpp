// Every number of a scenario is finite: the checks after this one compare, and compare
// nothing on NaN.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "checks.h"
#include "validation_messages.h"

namespace stsopt::scenario_checks {

using validation::ComputedNumber;
using validation::Fail;
using validation::FormatNumber;
using validation::Got;

bool NumbersAreFinite(const Scenario& s, std::string* error) {
  // Before anything that walks the stacks: a huge list is refused, not checked one by one.
  if (s.stacks.size() > static_cast<size_t>(kMaxStacks)) {
    return Fail(error, "stacks: at most " + std::to_string(kMaxStacks) +
                           " stacks (a real bay has about 40; got " +
                           std::to_string(s.stacks.size()) + ")");
  }
  // Finiteness first: every comparison below is meaningless on NaN.
  std::vector<std::pair<std::string, double>> numbers = {
      {"crane.trolley_mass", s.crane.trolley_mass},
      {"crane.payload_mass", s.crane.payload_mass},
      {"crane.gravity", s.crane.gravity},
      {"regeneration.trolley", s.regeneration.trolley},
      {"regeneration.hoist", s.regeneration.hoist},
      {"rail_height", s.rail_height},
      {"start.x", s.start.x},
      {"start.depth", s.start.depth},
      {"end.x", s.end.x},
      {"end.depth", s.end.depth},
      {"start.lift", s.start.vertical_travel},
      {"end.lower", s.end.vertical_travel},
      {"limits.min_depth", s.limits.min_depth},
      {"limits.rope_length[0]", s.limits.rope_length.min},
      {"limits.rope_length[1]", s.limits.rope_length.max},
      {"limits.sway_angle", s.limits.sway_angle},
      {"limits.trolley_force[0]", s.limits.trolley_force.min},
      {"limits.trolley_force[1]", s.limits.trolley_force.max},
      {"limits.hoist_force[0]", s.limits.hoist_force.min},
      {"limits.hoist_force[1]", s.limits.hoist_force.max},
      {"limits.clearance", s.limits.clearance},
      {"discretization.grading", s.discretization.grading},
      {"alpha", s.alpha},
      {"objective.time_scale", s.objective.time_scale},
      {"objective.energy_scale", s.objective.energy_scale},
      {"drives.speed_loop_bandwidth", s.drives.speed_loop_bandwidth},
  };
  for (const auto& [path, limit] : DriveLimits(s.limits)) {
    if (limit.has_value()) numbers.emplace_back(path, *limit);
  }
  if (s.container.has_value()) {
    numbers.emplace_back("container.width", s.container->width);
    numbers.emplace_back("container.height", s.container->height);
  }
  for (size_t i = 0; i < s.stacks.size(); ++i) {
    numbers.emplace_back(StackPath(i) + ".from", s.stacks[i].from);
    numbers.emplace_back(StackPath(i) + ".to", s.stacks[i].to);
    numbers.emplace_back(StackPath(i) + ".height", s.stacks[i].height);
  }
  for (const auto& [path, value] : numbers) {
    if (!std::isfinite(value)) return Fail(error, path + ": must be a finite number" + Got(value));
  }
  return true;
}

}  // namespace stsopt::scenario_checks
