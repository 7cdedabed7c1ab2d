#include "transcription/grid_obstacles.h"

#include <algorithm>

namespace stsopt::transcription {

double HighestStackWithin(const Scenario& scenario, double from, double to) {
  double height = 0.0;
  // Stacks are closed, the interval open: a stack that only touches an end does not reach in.
  for (const Stack& stack : scenario.stacks)
    if (stack.from < to && stack.to > from) height = std::max(height, stack.height);
  return height;
}

GridObstacles ObstaclesOn(const Scenario& scenario, const std::vector<double>& grid) {
  const int intervals = static_cast<int>(grid.size()) - 1;
  GridObstacles obstacles;
  obstacles.within_interval.resize(intervals);
  for (int k = 0; k < intervals; ++k)
    obstacles.within_interval[k] = HighestStackWithin(scenario, grid[k], grid[k + 1]);
  obstacles.around_point.resize(intervals + 1);
  for (int k = 0; k <= intervals; ++k) {
    double height = scenario.StackHeightAt(grid[k]);
    if (k > 0) height = std::max(height, obstacles.within_interval[k - 1]);
    if (k < intervals) height = std::max(height, obstacles.within_interval[k]);
    obstacles.around_point[k] = height;
  }
  return obstacles;
}

}  // namespace stsopt::transcription
