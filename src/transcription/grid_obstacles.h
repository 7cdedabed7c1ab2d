// The stacks each point of a grid has to clear, on a grid whose points need not lie on the
// stack edges (a graded grid, or a uniform one whose spacing does not divide the stack widths).
//
// Between grid points the state is a polynomial, for d = 1 a straight line; a line between two
// nodes that are both clear of the highest stack over the interval is clear all along it. So a
// grid point has to clear the stack at it and the highest stack reaching into the open interval
// on either side, and a point inside an interval the highest stack reaching into that interval.
// Where every stack edge is a grid point (the paper's uniform grid, N a multiple of 10) this is
// exactly s(x_p) at every node; elsewhere it is conservative by less than one interval on the low
// side of an edge: the payload is lifted over a higher stack one grid point early.
#pragma once

#include <vector>

#include "stsopt/scenario.h"

namespace stsopt::transcription {

struct GridObstacles {
  std::vector<double> around_point;     // N + 1: stack height grid point k has to clear
  std::vector<double> within_interval;  // N: the same for the points inside interval k
};

// The highest stack reaching into the open interval (from, to); 0 (the ground) where none does.
double HighestStackWithin(const Scenario& scenario, double from, double to);

GridObstacles ObstaclesOn(const Scenario& scenario, const std::vector<double>& grid);

}  // namespace stsopt::transcription
