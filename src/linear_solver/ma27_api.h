// Our sparse LDL^T behind IPOPT's MA27 interface: IPOPT's HSL loader takes the four MA27 entry
// points from us (LSL_setMA27), so `linear_solver=ma27` factors with BlockLdlt (fixed 1x1 and
// 2x2 pivots), falling back to PivotingLdlt. No HSL library is involved. Each ma27ad_ call
// (IPOPT's main system, the restoration phase's) creates an instance; its handle travels in
// IKEEP (to ma27bd_) and IW (to ma27cd_), the arrays IPOPT keeps per linear solver, so several
// instances coexist.
#pragma once

#include <vector>

#include "linear_solver/stage_ldlt.h"

namespace stsopt::linear_solver {

// Registers the functions with IPOPT's loader; idempotent, thread-safe.
void InstallMa27Api();

// Instances created on this thread while a scope lives are freed when it ends (IPOPT has no
// "free" call in the MA27 API). Open one around each IpoptApplication::OptimizeTNLP.
class Ma27InstanceScope {
 public:
  Ma27InstanceScope();
  ~Ma27InstanceScope();
  Ma27InstanceScope(const Ma27InstanceScope&) = delete;
  Ma27InstanceScope& operator=(const Ma27InstanceScope&) = delete;

 private:
  std::vector<int> handles_;
  std::vector<int>* outer_;  // the enclosing scope's list, restored at the end
};

// While a scope lives, an analysis (ma27ad_) on this thread of a matrix of `partition`'s
// dimension whose pattern fits it (StageLdlt::Analyse) makes an instance that factors in that
// stage order (StageLdlt: the exact inertia, singular reports, refinement as below); any other
// makes the usual one. IPOPT's restoration phase reduces its system to one of the main system's
// size and layout before it gets here, so it is factored in stage order too.
class Ma27StageOrderScope {
 public:
  explicit Ma27StageOrderScope(StagePartition partition);
  ~Ma27StageOrderScope();
  Ma27StageOrderScope(const Ma27StageOrderScope&) = delete;
  Ma27StageOrderScope& operator=(const Ma27StageOrderScope&) = delete;

 private:
  StagePartition partition_;
  const StagePartition* outer_;
};

// What the MA27-API solver did on this thread since the last reset (for benchmarks).
struct Ma27Statistics {
  int analyses = 0;
  int factorizations = 0;
  // Of those, redone with threshold pivoting (a fixed pivot failed the test).
  int pivoting_factorizations = 0;
  int stage_factorizations = 0;  // by StageLdlt (Ma27StageOrderScope)
  // Of those, whose solves went to the pivoting factorization (a refined residual above 1e-10).
  int stage_replacements = 0;
  int singular_reports = 0;
  int solves = 0;
  int refinement_steps = 0;
  double worst_relative_residual = 0;
  double factor_seconds = 0;
  double solve_seconds = 0;
};
Ma27Statistics Ma27ThreadStatistics();
void ResetMa27ThreadStatistics();

}  // namespace stsopt::linear_solver

extern "C" {
// The MA27 entry points as IPOPT 3.11 calls them (HSLLoader.h's ma27*_t).
void stsopt_ma27ad(int* N, int* NZ, const int* IRN, const int* ICN, int* IW, int* LIW, int* IKEEP,
                   int* IW1, int* NSTEPS, int* IFLAG, int* ICNTL, double* CNTL, int* INFO,
                   double* OPS);
void stsopt_ma27bd(int* N, int* NZ, const int* IRN, const int* ICN, double* A, int* LA, int* IW,
                   int* LIW, int* IKEEP, int* NSTEPS, int* MAXFRT, int* IW1, int* ICNTL,
                   double* CNTL, int* INFO);
void stsopt_ma27cd(int* N, double* A, int* LA, int* IW, int* LIW, double* W, int* MAXFRT,
                   double* RHS, int* IW1, int* NSTEPS, int* ICNTL, double* CNTL);
void stsopt_ma27id(int* ICNTL, double* CNTL);
}
