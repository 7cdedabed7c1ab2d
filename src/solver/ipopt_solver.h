// Solves an nlp::Problem with IPOPT. Its implementation, with kkt_backend.cpp, is the only
// code that includes IPOPT's headers.
#pragma once

#include <map>
#include <string>

#include "nlp/problem.h"
#include "solver/nlp_solver.h"
#include "stsopt/solve.h"

namespace stsopt::solver {

// What every optimizer takes (nlp/solver_types.h) and what only IPOPT does.
struct IpoptSettings : nlp::SolverSettings {
  Backend backend = Backend::kIpoptMumps;  // the KKT solve (kkt_backend.h)
  std::map<std::string, std::string> options;  // expert options, applied last
  // Stop (IpoptResult::stalled) once this many iterations have needed a Hessian regularization
  // of kStallRegularization or more; 0: never. SolveWithIpopt sets it on a cold start that it
  // may retry, so that a start IPOPT is lost on costs seconds, not the whole time limit.
  int stall_iterations = 0;
};

// A healthy solve regularizes the Hessian by 1e3 at most (README, "Solve one move").
inline constexpr double kStallRegularization = 1e6;
// Iterations at or above it before a retriable cold start is given up. On 40 random scenarios
// (bench/random_study.py) no start that converged reached 1e6 (the most 9.3e5, in 24
// iterations above 1e4); the stalled ones passed it about 100 iterations in, and then took
// 1-5 s an iteration (inertia corrections), never converging in 120 s.
inline constexpr int kColdStartStallIterations = 5;

// total_time is inside IpoptApplication::OptimizeTNLP, kkt_time IPOPT's PDSystemSolverTotal.
struct IpoptResult : nlp::SolverResult {
  bool stalled = false;  // stopped by IpoptSettings::stall_iterations
};

// Checks that every expert option exists and its value parses as the option's type.
bool ValidateIpoptOptions(const std::map<std::string, std::string>& options, std::string* error);

// `warm_start`, if not null and its x of the problem's size, starts IPOPT there: primal and
// dual with all three multiplier arrays, primal only with none; anything else is kInvalidInput.
// A cold start (no warm start given) that IPOPT gives up on is retried once with another start
// (ipopt_cold_retry.cpp); the result then counts both attempts and its message says so.
IpoptResult SolveWithIpopt(const nlp::Problem& problem, const IpoptSettings& settings,
                           const NlpIterate* warm_start);

// One IPOPT run as above, never retried.
IpoptResult RunIpopt(const nlp::Problem& problem, const IpoptSettings& settings,
                     const NlpIterate* warm_start);

}  // namespace stsopt::solver
