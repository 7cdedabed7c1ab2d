// The container's footprint as a stack profile for a point payload (Scenario::FootprintStacks).
#include <algorithm>
#include <vector>

#include "stsopt/scenario.h"

namespace stsopt {

std::vector<Stack> Scenario::FootprintStacks() const {
  if (!container.has_value()) return stacks;
  const double half_width = 0.5 * container->width;
  const double travel_from = std::min(start.x, end.x), travel_to = std::max(start.x, end.x);
  // Stacks are closed, so the window [x - w/2, x + w/2] meets a stack exactly when x lies in
  // [from - w/2, to + w/2]: the dilated stacks, closed too.
  std::vector<Stack> widened;
  std::vector<double> edges{travel_from, travel_to};
  for (const Stack& stack : stacks) {
    const Stack wide{std::max(stack.from - half_width, travel_from),
                     std::min(stack.to + half_width, travel_to), stack.height};
    widened.push_back(wide);
    edges.push_back(wide.from);
    edges.push_back(wide.to);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  // Between two neighbouring edges the covering set is constant: the highest covering stack.
  std::vector<Stack> profile;
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    const double from = edges[i], to = edges[i + 1];
    bool covered = false;
    double height = 0.0;
    for (const Stack& wide : widened) {
      if (wide.from <= from && wide.to >= to) {
        height = covered ? std::max(height, wide.height) : wide.height;
        covered = true;
      }
    }
    if (!covered) continue;
    // Equal heights that touch are one stack; StackHeightAt takes the higher at a step.
    if (!profile.empty() && profile.back().to == from && profile.back().height == height) {
      profile.back().to = to;
    } else {
      profile.push_back({from, to, height});
    }
  }
  return profile;
}

Scenario Scenario::PointPayload() const {
  Scenario point = *this;
  point.stacks = FootprintStacks();
  point.container.reset();
  return point;
}

}  // namespace stsopt
