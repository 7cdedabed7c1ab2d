// Gauss-Legendre points on the unit interval: the collocation points of each interval.
#pragma once

#include <vector>

namespace stsopt::transcription {

// The `degree` roots of the Legendre polynomial of that degree, mapped to (0, 1), ascending.
// Neither end is a root: at x_end the speed is zero and the dynamics cannot be collocated there.
std::vector<double> GaussLegendrePoints(int degree);

}  // namespace stsopt::transcription
