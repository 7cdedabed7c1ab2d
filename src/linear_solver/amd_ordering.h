// A fill-reducing elimination order of a symmetric pattern: SuiteSparse's approximate minimum
// degree. order[k] is the row eliminated k-th.
#pragma once

#include <array>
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

// The rows of one pivot, eliminated in turn: {row, -1} for a 1x1 pivot.
using PivotGroup = std::array<int, 2>;

// The groups (each row in one) in AMD order of the graph in which each group is one node.
std::vector<PivotGroup> AmdOnGroups(const SymmetricMatrix& matrix,
                                    const std::vector<PivotGroup>& groups);
// The rows of the groups in turn.
std::vector<int> Flatten(const std::vector<PivotGroup>& groups);

// 2x2 pivots fixed in the analysis (MA57's matching option, greedily): each row whose diagonal
// is weak (|a_ii| <= weak_diagonal * its row's largest entry: a constraint row, a variable
// without Hessian diagonal whose barrier term is small) is paired with a row it has an entry
// in, the entries largest against both rows' largest entries first, and the pairs and the
// rows left single are ordered by AMD on the compressed graph. Needs the values.
std::vector<PivotGroup> PairedAmdOrdering(const SymmetricMatrix& matrix, double weak_diagonal);

}  // namespace stsopt::linear_solver
