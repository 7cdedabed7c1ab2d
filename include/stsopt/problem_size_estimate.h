// How large a scenario's NLP will be, and whether the machine can solve it, known before the
// transcription is built (README, "Scenario files": sizes and memory).
#pragma once

#include <string>

#include "stsopt/scenario.h"

namespace stsopt {

// Counts of the NLP, as doubles: an estimate may be past what an int holds.
struct ProblemSizeEstimate {
  double variables = 0.0;
  double constraints = 0.0;
  double jacobian_nonzeros = 0.0;
  double hessian_nonzeros = 0.0;
  double bytes = 0.0;  // what a solve with IPOPT and MUMPS reserves, roughly
};

// From two small transcriptions of `scenario` (every size is affine in the number of
// intervals; exact for N <= 32), so it costs milliseconds whatever N is. `scenario` must be
// valid (Scenario::IsValid).
ProblemSizeEstimate EstimateProblemSize(const Scenario& scenario);

// The bytes of the estimate: MUMPS' factor with the reserve IPOPT asks for, the KKT matrix
// and IPOPT's vectors.
double EstimatedSolveBytes(const ProblemSizeEstimate& sizes);

// MemAvailable of /proc/meminfo [bytes]; 0 when it cannot be read.
double AvailableMemoryBytes();

// False, naming discretization.intervals and the estimate in GiB in *error, when the estimate
// exceeds `memory_limit` [bytes] (0: none) or the memory available, whichever is less.
bool CheckMemoryEstimate(const Scenario& scenario, double memory_limit, std::string* error);

}  // namespace stsopt
