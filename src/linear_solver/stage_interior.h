// Condensing one stage to its interface (issue 10): the stage's interior rows (those that
// couple to no other stage) are eliminated from its dense block with 1x1 and 2x2 pivots in a
// fixed order, each accepted only where it passes the threshold test, so that only the
// interface rows (and any interior row whose pivot failed) reach the dense Bunch-Kaufman
// factorization of StageLdlt. The block is stored densely, but the elimination skips zeros:
// a pivot costs the square of its column's nonzeros, not of the block.
// - 1x1 pivot d of row k: |d| > u max_i |a_ik| and |d| > tolerance times the row's scale.
// - Otherwise a 2x2 pivot with the interior row j of k's largest entry: D = [d b; b e] must
//   have both eigenvalues above tolerance times the rows' scale, and |D^-1| [c_k; c_j] <= 1/u
//   (c the columns' largest entries outside D; Duff and Reid's test, as MA27 and MA57 use).
// - Otherwise row k stays in the block for the dense factorization (pivoting there).
// The inertia of the accepted pivots is exact by Sylvester (a 2x2 block by its eigenvalues),
// and the block left is their Schur complement (Haynsworth).
#pragma once

#include <utility>
#include <vector>

namespace stsopt::linear_solver {

// The two eigenvalues of [a b; b c], the large one first, the small one without cancellation.
std::pair<double, double> TwoByTwoEigenvalues(double a, double b, double c);

// The accepted pivots of one stage: L's columns (rows as positions in the caller's vector) and
// D^-1 of each 1x1 or 2x2 pivot.
struct InteriorFactor {
  struct Pivot {
    int size = 1;
    int rows[2] = {0, 0};
    double inverse[3] = {0, 0, 0};  // D^-1 (0,0), (1,0), (1,1)
    int first = 0, last = 0;        // its multipliers in `row`, `l0`, `l1`
  };
  std::vector<Pivot> pivots;
  std::vector<int> row;
  std::vector<double> l0, l1;  // l1 for the second column of a 2x2 pivot

  void Clear();
  // z := L^-1 z with D^-1 applied (the forward half of the solve) and z := L^-T z.
  void Forward(double* z) const;
  void Backward(double* z) const;
  long long entries() const { return static_cast<long long>(row.size()) + 3 * pivots.size(); }
};

struct InteriorResult {
  int positive = 0, negative = 0;
  int one_by_one = 0, two_by_two = 0, left = 0;  // pivots accepted; rows left for the block
};

// `block`: size x size, column-major, both triangles; `position[i]` is local row i's position
// (what InteriorFactor stores). `order`: the interior rows' local indices in elimination order;
// `interior[i]` says which local rows may be a 2x2 partner. Eliminated rows are marked in
// `eliminated`; their rows and columns of `block` are left stale, the rest is the Schur
// complement.
InteriorResult CondenseInterior(double* block, int size, const int* position,
                                const std::vector<int>& order, const std::vector<char>& interior,
                                const std::vector<double>& scale, double threshold,
                                double tolerance, std::vector<char>* eliminated,
                                InteriorFactor* factor);

}  // namespace stsopt::linear_solver
