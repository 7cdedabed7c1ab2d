// Records the matrices IPOPT 3.11 hands its MA27 linear solver while our MA27 functions
// (linear_solver/ma27_api.h) serve it: each ma27ad_ pattern and each ma27bd_ factorization's
// values, with what our functions answered (tests/test_kkt_stage_order.cpp,
// bench/stage_ldlt_benchmark.cpp).
#pragma once

#include <HSLLoader.h>

#include <map>
#include <vector>

#include "linear_solver/ma27_api.h"

namespace stsopt::linear_solver {

struct RecordedPattern {
  int dimension = 0;
  std::vector<int> rows, cols;  // 1-based lower-triangle triplets, duplicates included
};
struct RecordedFactorization {
  int pattern = 0;
  std::vector<double> values;
  int info1 = 0, negative = 0;  // INFO(1) and INFO(15) returned to IPOPT
};
struct Ma27Recording {
  std::vector<RecordedPattern> patterns;
  std::map<int, int> pattern_of_handle;  // IKEEP[1] -> patterns
  std::vector<RecordedFactorization> factorizations;
};

inline Ma27Recording& TheMa27Recording() {
  static Ma27Recording recording;
  return recording;
}

inline void RecordingMa27ad(int* N, int* NZ, const int* IRN, const int* ICN, int* IW, int* LIW,
                            int* IKEEP, int* IW1, int* NSTEPS, int* IFLAG, int* ICNTL,
                            double* CNTL, int* INFO, double* OPS) {
  stsopt_ma27ad(N, NZ, IRN, ICN, IW, LIW, IKEEP, IW1, NSTEPS, IFLAG, ICNTL, CNTL, INFO, OPS);
  Ma27Recording& recording = TheMa27Recording();
  recording.patterns.push_back(
      {*N, std::vector<int>(IRN, IRN + *NZ), std::vector<int>(ICN, ICN + *NZ)});
  recording.pattern_of_handle[IKEEP[1]] = static_cast<int>(recording.patterns.size()) - 1;
}

inline void RecordingMa27bd(int* N, int* NZ, const int* IRN, const int* ICN, double* A, int* LA,
                            int* IW, int* LIW, int* IKEEP, int* NSTEPS, int* MAXFRT, int* IW1,
                            int* ICNTL, double* CNTL, int* INFO) {
  Ma27Recording& recording = TheMa27Recording();
  RecordedFactorization f;
  f.pattern = recording.pattern_of_handle.at(IKEEP[1]);
  f.values.assign(A, A + *NZ);
  stsopt_ma27bd(N, NZ, IRN, ICN, A, LA, IW, LIW, IKEEP, NSTEPS, MAXFRT, IW1, ICNTL, CNTL, INFO);
  f.info1 = INFO[0];
  f.negative = INFO[14];
  recording.factorizations.push_back(std::move(f));
}

// While it lives, IPOPT's MA27 calls (linear_solver=ma27, the ipopt-ldl backend) are recorded.
class RecordMa27Calls {
 public:
  RecordMa27Calls() {
    InstallMa27Api();  // ours first (it registers once), then the recording wrappers
    TheMa27Recording() = Ma27Recording();
    LSL_setMA27(RecordingMa27ad, RecordingMa27bd, stsopt_ma27cd, stsopt_ma27id);
  }
  ~RecordMa27Calls() { LSL_setMA27(stsopt_ma27ad, stsopt_ma27bd, stsopt_ma27cd, stsopt_ma27id); }
  RecordMa27Calls(const RecordMa27Calls&) = delete;
  RecordMa27Calls& operator=(const RecordMa27Calls&) = delete;
};

}  // namespace stsopt::linear_solver
