// Where the intervals of the spatial grid lie.
#pragma once

#include <vector>

#include "stsopt/scenario.h"

namespace stsopt::transcription {

// N + 1 interval boundaries from x_start to x_end (both exact), equally spaced.
std::vector<double> UniformGrid(double x_start, double x_end, int intervals);

// N + 1 boundaries at x_start + L ((1 - g) u + g (1 - cos(pi u)) / 2), u = k / N: uniform at
// g = 0 (exactly UniformGrid), the full cosine at g = 1. Increasing for g in [0, 1], exact at
// both ends and symmetric about the middle (mirrored, so symmetric to the last bit).
std::vector<double> GradedGrid(double x_start, double x_end, int intervals, double grading);

// The grid scenario.discretization asks for, from start.x to end.x, with every point within
// 1e-9 of the length of a stack edge moved onto that edge.
std::vector<double> GridOf(const Scenario& scenario);

}  // namespace stsopt::transcription
