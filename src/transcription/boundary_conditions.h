// The rest points at both ends of the move: at rest, rope length equal to depth, time and
// energies starting at zero; and whether the grid can hold them without cutting a stack.
#pragma once

#include <string>
#include <vector>

#include "stsopt/scenario.h"
#include "transcription/grid_obstacles.h"
#include "transcription/variable_layout.h"

namespace stsopt::transcription {

// Fixes the first and last node's states in the variable bounds. The rest depths replace the
// depth bounds there: they need not keep limits.clearance (see Limits), and RestPointConflict
// has checked that they clear the stacks beside them.
void FixRestPoints(const Scenario& scenario, const VariableLayout& layout,
                   std::vector<double>* lower, std::vector<double>* upper);

// Why `grid` cannot hold the rest points (empty when it can): a rest point deeper than the top
// of a stack that reaches into its interval would be joined to the next grid point through that
// stack, and no bound of ours could stop it.
std::string RestPointConflict(const Scenario& scenario, const std::vector<double>& grid,
                              const GridObstacles& obstacles);

}  // namespace stsopt::transcription
