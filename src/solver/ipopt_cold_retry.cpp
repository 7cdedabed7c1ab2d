// The retry policy of SolveWithIpopt: a cold start that IPOPT gave up on (diverging,
// restoration failed, or a point of locally minimal infeasibility) gets one more try with bound
// multipliers started at 1 instead of mu / slack and MUMPS pivoting more carefully (pivtol
// 1e-4): mu-based diverges on a graded N 30 grid around one tall stack and stops "infeasible"
// on the paper with a 2 cm clearance; this start converges on both (70 and 180 iterations).
// A cold start that stalls (kColdStartStallIterations iterations at a Hessian regularization
// of 1e6 or more) is stopped and retried with the constant bound multipliers alone: on random
// real-scale scenarios with the spatial phase such starts crawled at 1-5 s an iteration to the
// time limit; the constant start converges there in 5-12 s, and with mumps_pivtol 1e-4 beside
// it in up to 110 s (README, "Robustness checks"). The retry itself runs to its end.
// Both attempts count. A user who sets either option has chosen the start: no retry.
#include "solver/ipopt_solver.h"
#include "util/format.h"

namespace stsopt::solver {

IpoptResult SolveWithIpopt(const nlp::Problem& problem, const IpoptSettings& settings,
                           const NlpIterate* warm_start) {
  const bool retriable = warm_start == nullptr &&
                         settings.options.count("bound_mult_init_method") == 0 &&
                         settings.options.count("mumps_pivtol") == 0;
  IpoptSettings first = settings;
  if (retriable) first.stall_iterations = kColdStartStallIterations;
  IpoptResult result = RunIpopt(problem, first, warm_start);
  const bool gave_up = result.status == SolveStatus::kFailed ||
                       result.status == SolveStatus::kInfeasible || result.stalled;
  if (!retriable || !gave_up) return result;
  IpoptSettings retry = settings;
  retry.stall_iterations = 0;
  retry.options["bound_mult_init_method"] = "constant";
  if (!result.stalled) retry.options["mumps_pivtol"] = "1e-4";
  const std::string retry_settings =
      result.stalled ? "bound_mult_init_method constant"
                     : "bound_mult_init_method constant, mumps_pivtol 1e-4";
  const int first_iterations = result.iterations;
  const double first_time = result.total_time, first_evaluation = result.evaluation_time;
  const double first_kkt = result.kkt_time;
  const std::string first_status =
      result.stalled ? util::Format("a stalled start (Hessian regularization >= %g in %d "
                                    "iterations)", kStallRegularization, first.stall_iterations)
                     : result.status_name;
  result = RunIpopt(problem, retry, nullptr);
  result.iterations += first_iterations;
  result.total_time += first_time;
  result.evaluation_time += first_evaluation;
  result.kkt_time += first_kkt;
  if (!result.message.empty()) result.message += "; ";
  result.message += "retried cold (" + retry_settings + ") after " + first_status;
  return result;
}

}  // namespace stsopt::solver
