// Solves an nlp::Problem with IPOPT. The only file that knows IPOPT exists.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nlp/problem.h"
#include "stsopt/solve.h"

namespace stsopt::solver {

struct IpoptSettings {
  Backend backend = Backend::kIpoptMumps;  // the KKT solve (kkt_backend.h)
  int max_iterations = 3000;
  double tolerance = 1e-8;
  double complementarity_tolerance = 1e-10;
  int print_level = 0;
  std::map<std::string, std::string> options;  // expert options, applied last
  std::function<void(const SolveProgress&)> progress;  // after each iteration, when set
  // Stop after the iteration that passes this instant (SolveOptions::time_limit); shared by a
  // cold retry. Unset: no limit.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  double time_limit = 0.0;  // [s] what the deadline came from, for the message
  // Stop (IpoptResult::stalled) once this many iterations have needed a Hessian regularization
  // of kStallRegularization or more; 0: never. SolveWithIpopt sets it on a cold start that it
  // may retry, so that a start IPOPT is lost on costs seconds, not the whole time limit.
  int stall_iterations = 0;
  // Keep IPOPT's adaptive barrier rule from falling back to its monotone mode, as a warm start
  // always does. Solve sets it on the cold start of a slow move (solve.cpp says why).
  bool never_monotone_barrier = false;
};

// A healthy solve regularizes the Hessian by 1e3 at most (README, "Solve one move").
inline constexpr double kStallRegularization = 1e6;
// Iterations at or above it before a retriable cold start is given up. On 40 random scenarios
// (bench/random_study.py) no start that converged reached 1e6 (the most 9.3e5, in 24
// iterations above 1e4); the stalled ones passed it about 100 iterations in, and then took
// 1-5 s an iteration (inertia corrections), never converging in 120 s.
inline constexpr int kColdStartStallIterations = 5;

struct IpoptResult {
  SolveStatus status = SolveStatus::kFailed;
  std::string status_name;  // IPOPT's ApplicationReturnStatus, spelled as IPOPT does
  std::string message;
  int iterations = 0;
  double objective = 0.0;
  double total_time = 0.0;       // inside IpoptApplication::OptimizeTNLP
  double evaluation_time = 0.0;  // in our callbacks
  double kkt_time = 0.0;  // IPOPT's PDSystemSolverTotal: factorizations, solves, refinement
  NlpIterate solution;           // primal and dual at the end
  bool stalled = false;          // stopped by IpoptSettings::stall_iterations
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
