#include <string>

#include "stsopt/solve.h"
#include "util/enum_names.h"
#include "util/format.h"

namespace stsopt {

const std::vector<SolveStatus>& AllSolveStatuses() {
  static const std::vector<SolveStatus> statuses{
      SolveStatus::kConverged,      SolveStatus::kAcceptable, SolveStatus::kInfeasible,
      SolveStatus::kIterationLimit, SolveStatus::kTimeLimit,  SolveStatus::kFailed,
      SolveStatus::kInvalidInput};
  return statuses;
}

bool SolveStatusFromString(const std::string& name, SolveStatus* status) {
  return util::EnumFromName(AllSolveStatuses(), name, status);
}

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kAcceptable: return "acceptable";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kIterationLimit: return "iteration_limit";
    case SolveStatus::kTimeLimit: return "time_limit";
    case SolveStatus::kFailed: return "failed";
    case SolveStatus::kInvalidInput: return "invalid_input";
  }
  return "failed";
}

using util::Format;

std::string SolveSummary::BriefReport() const {
  return Format("%s (%s), objective %.6g, %d iterations, %.3f s", ToString(status),
                solver_status.c_str(), objective, iterations, wall_time);
}

std::string SolveSummary::FullReport() const {
  std::string r;
  r += Format("Status              %s (%s: %s)\n", ToString(status), OptimizerName(backend),
              solver_status.c_str());
  if (!message.empty()) r += Format("Message             %s\n", message.c_str());
  r += Format("Backend             %s\n", ToString(backend));
  r += Format("Objective           %.10g\n", objective);
  r += Format("Iterations          %d\n", iterations);
  r += Format("Problem             %d variables, %d constraints\n", num_variables, num_constraints);
  r += Format("                    %d Jacobian and %d Hessian non-zeros\n", jacobian_nonzeros,
              hessian_nonzeros);
  const double share = wall_time > 0 ? 100.0 / wall_time : 0.0;
  r += Format("Time                %.4f s\n", wall_time);
  r += Format("  evaluation        %.4f s (%4.1f %%) model, constraints, derivatives\n",
              evaluation_time, evaluation_time * share);
  r += Format("  solver            %.4f s (%4.1f %%) %s and its linear solver\n", solver_time,
              solver_time * share, OptimizerName(backend));
  if (kkt_time > 0)
    r += Format("    linear solve    %.4f s (%4.1f %%) factorizations and solves of the KKT system\n",
                kkt_time, kkt_time * share);
  const double other = wall_time - evaluation_time - solver_time;
  r += Format("  set-up            %.4f s (%4.1f %%) transcription, sparsity\n", other,
              other * share);
  return r;
}

}  // namespace stsopt
