#include "linear_solver/ma27_api.h"

#include <HSLLoader.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "linear_solver/amd_ordering.h"
#include "linear_solver/block_ldlt.h"
#include "linear_solver/pivoting_ldlt.h"
#include "linear_solver/stage_ldlt.h"
#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {
namespace {

using Clock = std::chrono::steady_clock;

// A pivot this small against its row's largest entry counts as zero: the matrix is reported
// singular (MA27's INFO(1) = 3), and IPOPT perturbs it (delta_c, then delta_x). IPOPT's own
// delta_c is at least about 1e-8 mu^(1/4) >= 1e-11 against entries of order one, well above.
constexpr double kZeroPivotTolerance = 1e-14;
constexpr int kMagic = 0x53545331;  // marks IKEEP / IW as holding one of our handles
// A diagonal this small against its row is weak (a constraint row, whose diagonal is IPOPT's
// delta_c, or a variable without Hessian diagonal whose barrier term is small): it is paired
// with a row it has an entry in into a 2x2 pivot fixed in the first analysis.
constexpr double kWeakDiagonal = 1e-6;
// The pivoting factorization whose pivots become the next fixed ones tests with at least this
// threshold: at IPOPT's default u = 1e-8 the next matrix fails the test in 41 % of the
// factorizations of the paper at N 100, at 1e-6 in 15 % (1e-4: 7 %, but a slower order).
constexpr double kSequenceThreshold = 1e-6;
// IPOPT sets CNTL(1) to ma27_pivtol (default 1e-8) and raises it toward ma27_pivtolmax when it
// wants more accurate solves; the threshold u of the pivoting factorization, clamped to MA27's
// range.
constexpr double kMinThreshold = 1e-12, kMaxThreshold = 0.5;
// A stage-ordered solve whose refined residual stays above this (IPOPT's residual_ratio_max is
// 1e-10) is redone, and the factorization's further solves made, by the pivoting
// factorization (1 of IPOPT's 172 matrices of the paper at N 100: 8.5e-10).
constexpr double kStageResidualLimit = 1e-10;

// Each factorization tries the factorization with 1x1 and 2x2 pivots fixed in the analysis
// first (fast, no pivoting) with the threshold test as its growth limit; where a pivot fails it
// (or is zero), the threshold-pivoting one factors the matrix (in the first analysis's order),
// and its pivots become the fixed ones. The fixed pivots are at first the pairs of
// PairedAmdOrdering on the first matrix's values.
struct Instance {
  SymmetricMatrix matrix;
  bool ordered = false;  // the order needs the first factorization's values
  BlockLdlt ldlt;
  PivotingLdlt pivoting;
  bool pivoted = false;  // the last factorization is the pivoting one
  bool staged = false;   // factored by `stage` in the scope's stage order instead
  StageLdlt stage;
  bool stage_replaced = false;  // this factorization's solves go the pivoting way instead
};

void Analyse(Instance* instance) {
  std::vector<PivotGroup> groups = PairedAmdOrdering(instance->matrix, kWeakDiagonal);
  instance->ldlt.Analyse(instance->matrix, groups);
  instance->pivoting.Analyse(instance->matrix, Flatten(groups));
  instance->ordered = true;
}

struct Registry {
  std::mutex mutex;
  std::vector<std::unique_ptr<Instance>> slots;  // handle h lives in slots[h - 1]
};
Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

thread_local std::vector<int>* scope_handles = nullptr;
thread_local const StagePartition* stage_partition = nullptr;
thread_local Ma27Statistics statistics;

int CreateInstance() {
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  auto free_slot = std::find(registry.slots.begin(), registry.slots.end(), nullptr);
  if (free_slot == registry.slots.end())
    free_slot = registry.slots.insert(registry.slots.end(), nullptr);
  *free_slot = std::make_unique<Instance>();
  const int handle = static_cast<int>(free_slot - registry.slots.begin()) + 1;
  if (scope_handles != nullptr) scope_handles->push_back(handle);
  return handle;
}

Instance* FindInstance(const int* keep) {
  if (keep[0] != kMagic) return nullptr;
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  const int handle = keep[1];
  if (handle < 1 || handle > static_cast<int>(registry.slots.size())) return nullptr;
  return registry.slots[handle - 1].get();
}

void ReleaseInstance(int handle) {
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  registry.slots[handle - 1].reset();
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

void InstallMa27Api() {
  static std::once_flag once;
  std::call_once(once, [] {
    LSL_setMA27(stsopt_ma27ad, stsopt_ma27bd, stsopt_ma27cd, stsopt_ma27id);
  });
}

Ma27InstanceScope::Ma27InstanceScope() : outer_(scope_handles) { scope_handles = &handles_; }

Ma27InstanceScope::~Ma27InstanceScope() {
  for (int handle : handles_) ReleaseInstance(handle);
  scope_handles = outer_;
}

Ma27StageOrderScope::Ma27StageOrderScope(StagePartition partition)
    : partition_(std::move(partition)), outer_(stage_partition) {
  stage_partition = &partition_;
}

Ma27StageOrderScope::~Ma27StageOrderScope() { stage_partition = outer_; }

Ma27Statistics Ma27ThreadStatistics() { return statistics; }
void ResetMa27ThreadStatistics() { statistics = Ma27Statistics(); }

}  // namespace stsopt::linear_solver

using stsopt::linear_solver::FindInstance;
using stsopt::linear_solver::Instance;
using stsopt::linear_solver::kMagic;
using stsopt::linear_solver::stage_partition;
using stsopt::linear_solver::statistics;

extern "C" {

void stsopt_ma27id(int* ICNTL, double* CNTL) {
  std::fill(ICNTL, ICNTL + 30, 0);
  std::fill(CNTL, CNTL + 5, 0.0);
  CNTL[0] = 0.1;  // MA27's threshold; IPOPT replaces it with its ma27_pivtol
}

void stsopt_ma27ad(int* N, int* NZ, const int* IRN, const int* ICN, int* /*IW*/, int* /*LIW*/,
                   int* IKEEP, int* /*IW1*/, int* NSTEPS, int* /*IFLAG*/, int* /*ICNTL*/,
                   double* /*CNTL*/, int* INFO, double* OPS) {
  using namespace stsopt::linear_solver;
  std::fill(INFO, INFO + 20, 0);
  if (*N < 1 || *NZ < 0) {
    INFO[0] = *N < 1 ? -1 : -2;
    return;
  }
  const int handle = CreateInstance();
  Instance* instance = nullptr;
  IKEEP[0] = kMagic;
  IKEEP[1] = handle;
  instance = FindInstance(IKEEP);
  int bad_entry = 0;
  if (!instance->matrix.SetPattern(*N, *NZ, IRN, ICN, &bad_entry)) {
    INFO[0] = 1;  // MA27: an index out of range (IPOPT reports it)
    INFO[1] = bad_entry + 1;
    return;
  }
  instance->ordered = false;
  std::string not_staged;
  instance->staged = stage_partition != nullptr &&
                     static_cast<int>(stage_partition->row_at.size()) == *N &&
                     instance->stage.Analyse(instance->matrix, *stage_partition, &not_staged);
  ++statistics.analyses;
  *NSTEPS = 1;
  *OPS = 0.0;
  INFO[4] = 1;  // NRLNEC: A need only hold the values; the factor lives in the instance
  INFO[5] = 2;  // NIRNEC: IW carries the handle to ma27cd_
}

void stsopt_ma27bd(int* /*N*/, int* /*NZ*/, const int* /*IRN*/, const int* /*ICN*/, double* A,
                   int* /*LA*/, int* IW, int* LIW, int* IKEEP, int* /*NSTEPS*/, int* MAXFRT,
                   int* /*IW1*/, int* /*ICNTL*/, double* CNTL, int* INFO) {
  using namespace stsopt::linear_solver;
  std::fill(INFO, INFO + 20, 0);
  Instance* instance = FindInstance(IKEEP);
  if (instance == nullptr || *LIW < 2) {
    INFO[0] = -1;
    return;
  }
  const Clock::time_point start = Clock::now();
  instance->matrix.SetValues(A);
  if (instance->staged) {
    instance->stage_replaced = false;
    const StageFactorResult staged = instance->stage.Factor(instance->matrix, {});
    statistics.factor_seconds += SecondsSince(start);
    ++statistics.factorizations;
    ++statistics.stage_factorizations;
    IW[0] = kMagic;
    IW[1] = IKEEP[1];
    *MAXFRT = 1;
    if (staged.factor.singular) {
      ++statistics.singular_reports;
      INFO[0] = 3;  // as below
      INFO[1] = staged.factor.rank;
      return;
    }
    INFO[14] = staged.factor.negative_eigenvalues;
    return;
  }
  if (!instance->ordered) Analyse(instance);
  const double threshold = std::clamp(CNTL[0], kMinThreshold, kMaxThreshold);
  FactorResult result =
      instance->ldlt.Factor(instance->matrix, kZeroPivotTolerance, 1.0 / threshold);
  instance->pivoted = result.singular || result.unstable;
  if (instance->pivoted) {
    const double pivoting_threshold = std::max(threshold, kSequenceThreshold);
    result = instance->pivoting.Factor(instance->matrix, pivoting_threshold, kZeroPivotTolerance);
    ++statistics.pivoting_factorizations;
    // The pivots that worked become the fixed pivots for the next factorizations: IPOPT's
    // matrices change little from one to the next.
    // (Ordering the next pivoting factorization by them too was slower: 1.26 s of CPU for the
    // paper at N 100 against 0.95 s.)
    if (!result.singular)
      instance->ldlt.Analyse(instance->matrix, instance->pivoting.PivotSequence());
  }
  statistics.factor_seconds += SecondsSince(start);
  ++statistics.factorizations;
  IW[0] = kMagic;
  IW[1] = IKEEP[1];
  *MAXFRT = 1;
  if (result.singular) {
    ++statistics.singular_reports;
    INFO[0] = 3;  // MA27: rank deficient; IPOPT then regularizes
    INFO[1] = result.rank;
    return;
  }
  INFO[14] = result.negative_eigenvalues;
}

void stsopt_ma27cd(int* /*N*/, double* /*A*/, int* /*LA*/, int* IW, int* /*LIW*/, double* /*W*/,
                   int* /*MAXFRT*/, double* RHS, int* /*IW1*/, int* /*NSTEPS*/, int* /*ICNTL*/,
                   double* CNTL) {
  using namespace stsopt::linear_solver;
  Instance* instance = FindInstance(IW);
  if (instance == nullptr) return;  // cannot happen after a successful ma27bd_
  const Clock::time_point start = Clock::now();
  SolveReport report;
  if (instance->staged && !instance->stage_replaced) {
    const std::vector<double> rhs(RHS, RHS + instance->matrix.dimension());
    report = instance->stage.Solve(instance->matrix, RHS);
    if (report.relative_residual > kStageResidualLimit) {
      if (!instance->ordered) Analyse(instance);
      const double threshold = std::max(std::clamp(CNTL[0], kMinThreshold, kMaxThreshold),
                                        kSequenceThreshold);
      if (!instance->pivoting.Factor(instance->matrix, threshold, kZeroPivotTolerance).singular) {
        instance->stage_replaced = true;
        ++statistics.stage_replacements;
        std::copy(rhs.begin(), rhs.end(), RHS);
        report = instance->pivoting.Solve(instance->matrix, RHS);
      }
    }
  } else {
    report = instance->staged || instance->pivoted ? instance->pivoting.Solve(instance->matrix, RHS)
                                                   : instance->ldlt.Solve(instance->matrix, RHS);
  }
  statistics.solve_seconds += SecondsSince(start);
  ++statistics.solves;
  statistics.refinement_steps += report.refinement_steps;
  statistics.worst_relative_residual =
      std::max(statistics.worst_relative_residual, report.relative_residual);
}

}  // extern "C"
