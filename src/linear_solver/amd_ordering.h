// A fill-reducing elimination order of a symmetric pattern: SuiteSparse's approximate minimum
// degree. order[k] is the row eliminated k-th.
#pragma once

#include <vector>

#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {

std::vector<int> AmdOrdering(const SymmetricMatrix& matrix);

// AMD on the graph in which each row whose diagonal is tiny (|a_ii| <= tiny_diagonal * its
// row's largest entry: a constraint row of a KKT matrix) is merged with the row of its largest
// entry (a variable); each pair is eliminated in a row, the variable first. A KKT matrix then
// keeps its constraint rows away from the front of the order, where their pivots are tiny.
// Needs the values, not only the pattern.
std::vector<int> MatchedAmdOrdering(const SymmetricMatrix& matrix, double tiny_diagonal);

}  // namespace stsopt::linear_solver
