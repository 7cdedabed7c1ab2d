// Where the intervals of the spatial grid lie.
#pragma once

#include <vector>

namespace stsopt::transcription {

// N + 1 interval boundaries from x_start to x_end (both exact), equally spaced.
std::vector<double> UniformGrid(double x_start, double x_end, int intervals);

}  // namespace stsopt::transcription
