// Block-tridiagonal LDL^T in stage order, for a KKT matrix with an optimal-control NLP's stage
// structure (nlp::StageStructure, issue 10). The rows are put in stage order and cut into
// consecutive stages such that every entry couples a stage only with itself or a neighbour;
// then, stage by stage, the stage's diagonal block (Schur-complemented by the stage before) is
// factored densely by Bunch-Kaufman (LAPACK's dsytrf, pivoting inside the block), and the
// coupling to the next stage is carried into the next stage's Schur complement:
//   S_0 = A_00,  S_k+1 = A_k+1,k+1 - C_k S_k^-1 C_k^T,  C_k = A_k+1,k.
// Only the rows of stage k + 1 that have an entry in C_k (the next stage's first node, as a
// transcription couples its stages), and the rows delayed (below), take part in the update.
// - Condensed first (StageFactorOptions::condense_interior, the default): the stage's block
//   holds its rows and, as a border, those rows of stage k + 1; the stage's rows are eliminated
//   sparsely with fixed-order 1x1 and 2x2 threshold pivots (stage_interior.h), and only the rows
//   whose pivots fail, the rows delayed in and the rows coupled to stage k - 1 (which take its
//   dense update) are factored densely as below; the border's Schur complement is what the
//   next stage takes (docs/performance.md, "Condensing each stage to its border").
// - Inertia: A is congruent to diag(S_0, S_1, ...) (Haynsworth), and each S_k to its BK D
//   (Sylvester); a 1x1 block counts by its sign, a 2x2 block by its two eigenvalues. Exact as
//   long as no eigenvalue of a D block is tiny.
// - A D block with an eigenvalue at most `pivot_tolerance` times its rows' largest original
//   entry counts as zero (the original entries, as BlockLdlt: measured against the Schur
//   complement's, which late IPOPT iterations inflate by 1e10 and more, a regular matrix of the
//   paper looked singular). A stage's block can be singular on its own while the matrix is not
//   (a constraint row whose variables all lie in the next stage's first node, or whose own
//   variables IPOPT fixed). So the rows of a zero pivot are delayed, as a multifrontal code
//   delays pivots: the stage is factored again without them, and they join the next stage's
//   block with their Schur complement so far, where BK pivots them against the rows they
//   couple with. Likewise when the update carried to the next stage has an entry above
//   `growth_limit` times its rows' largest entries (S_k nearly singular): the rows of the D
//   blocks with an eigenvalue below 1 / growth_limit of their rows' entries are delayed. A row
//   may be delayed through at most `max_delays` stages (IPOPT's first iterations on the paper,
//   with a zero Hessian, delay rows through up to 10); a zero pivot left after that, or in the
//   last stage, reports the matrix singular (as MA27's INFO(1) = 3, so IPOPT perturbs
//   delta_c). Growth that delaying cannot remove is accepted and counted (`growth_accepted`);
//   refinement and the residual the solve reports then say what accuracy is left.
// - Leaves first: a row whose only off-diagonal entry a is to a row of its own stage (IPOPT's
//   slack rows: the barrier term on the diagonal, -1 to the inequality's multiplier) is a 1x1
//   pivot d eliminated before the stages when |d| > leaf_threshold |a| (the threshold test,
//   growth at most 1 / leaf_threshold): its partner's diagonal takes -a^2 / d. A leaf that fails
//   the test stays in its stage's block. At 0.1 it passes every IPOPT matrix of the paper
//   (N 100) with the inertia our MA27 functions and Eigen find; at 1e-2 or below (every slack
//   a leaf, 25 % smaller blocks) two nearly singular ones (|lambda| 1e-10 against 1e4) got the
//   wrong inertia.
// - Solve: block forward and backward substitution with the stored S_k^-1 C_k^T, then
//   iterative refinement against the original matrix; the relative residual is reported.
#pragma once

#include <string>
#include <vector>

#include "linear_solver/iterative_refinement.h"
#include "linear_solver/sparse_ldlt.h"
#include "linear_solver/stage_interior.h"
#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {

// Rows in stage order (`row_at[p]` is the matrix row at position p) and the stages: stage s
// holds positions [stage_begin[s], stage_begin[s + 1]), stage_begin from 0 to the dimension.
struct StagePartition {
  std::vector<int> row_at;
  std::vector<int> stage_begin;
  int num_stages() const {
    return stage_begin.empty() ? 0 : static_cast<int>(stage_begin.size()) - 1;
  }
};
// The rows in their own order, cut at `stage_begin`.
StagePartition StagesInMatrixOrder(std::vector<int> stage_begin);

struct StageFactorOptions {
  double pivot_tolerance = 1e-14;
  double growth_limit = 1e8;  // IPOPT's default ma27_pivtol u = 1e-8 as a growth bound
  int max_delays = 20;
  double leaf_threshold = 0.1;  // u of the threshold test a leaf's pivot must pass
  // Condense each stage to its border first: eliminate the stage's rows sparsely with 1x1 and
  // 2x2 pivots in a fixed order, each where it passes the threshold test (stage_interior.h),
  // and factor densely only the rows whose pivots failed and those delayed in.
  bool condense_interior = true;
  double interior_threshold = 0.1;  // u of the sparse pivots' threshold test
  // Leave the rows coupled to the stage before (which take its dense Schur complement) to the
  // dense factorization: eliminated sparsely, 3 of IPOPT's 357 matrices of the paper at N 400
  // got one negative eigenvalue too many (IPOPT's 172 at N 100 all passed).
  bool dense_interface = true;
};

struct StageFactorResult {
  FactorResult factor;  // singular, rank, inertia (`unstable` is not used)
  int zero_eigenvalues = 0;  // in the stage that stopped the factorization (when singular)
  int leaf_pivots = 0;       // rows with one off-diagonal entry eliminated before the stages
  int delayed_rows = 0;      // rows delayed into the next stage, counted at each delay
  int refactorizations = 0;  // stage blocks factored again without their delayed rows
  int growth_accepted = 0;   // couplings whose growth exceeded the limit, left as they were
  double largest_growth = 0; // of the couplings carried, relative to the rows' entries
  int interior_pivots = 0;   // 1x1 and 2x2 pivots of the sparse elimination
  int interior_left = 0;     // rows whose sparse pivot failed, left for the dense blocks
  int dense_rows = 0;        // rows factored densely (Bunch-Kaufman), summed over the stages
};

class StageLdlt {
 public:
  // Checks `partition` against `matrix`'s pattern; false (and `error`) if it does not cover
  // every row exactly once or an entry couples stages that are not neighbours.
  bool Analyse(const SymmetricMatrix& matrix, StagePartition partition, std::string* error);
  StageFactorResult Factor(const SymmetricMatrix& matrix, const StageFactorOptions& options);
  // Solves A x = b in place (b becomes x), refining against `matrix` (the one factored); after
  // a singular factorization b is left as it is and the residual reported as 1.
  SolveReport Solve(const SymmetricMatrix& matrix, double* b) const;

  int dimension() const { return static_cast<int>(partition_.row_at.size()); }
  long long factor_entries() const;  // dense L of the stages and the carried couplings

 private:
  // One stage's elimination: the positions eliminated (the stage's rows and those delayed
  // into it, less those delayed out), their BK factors (lower, column-major) and pivots, and
  // W = S^-1 C^T for the rows of the next block it couples with (`carried_rows`).
  struct Group {
    InteriorFactor interior;  // the sparse pivots, eliminated first
    std::vector<int> eliminated;
    std::vector<double> factor;
    std::vector<int> pivots;
    std::vector<int> carried_rows;
    std::vector<double> carried;  // eliminated.size() x carried_rows.size()
  };
  void SolveOnce(double* b) const;
  void OrderInteriors(const SymmetricMatrix& matrix);

  StagePartition partition_;
  std::vector<int> position_of_, stage_of_position_;
  // Per stage s > 0: the positions of stage s with an entry in A_s,s-1.
  std::vector<std::vector<int>> coupled_rows_;
  // Rows with a single off-diagonal entry, to a row of their own stage (IPOPT's slacks, whose
  // one entry is the -1 to their inequality's multiplier): by position, the partner (-1 if not
  // a leaf) and where the diagonal and the entry are in the matrix's values (-1: no diagonal).
  std::vector<int> leaf_partner_, leaf_diagonal_slot_, leaf_entry_slot_;
  // Per stage: its rows in the order of the sparse elimination (leaves first, then minimum
  // degree on the graph of the stage's block, the border never eliminated).
  std::vector<std::vector<int>> interior_order_;
  struct Leaf {
    int row = 0, partner = 0;  // positions
    double pivot = 0, entry = 0;
  };
  std::vector<Leaf> leaves_;  // eliminated in the last factorization, by position
  std::vector<Group> groups_;
  bool singular_ = false;
  mutable std::vector<double> work_, residual_, correction_, correction_local_;
};

}  // namespace stsopt::linear_solver
