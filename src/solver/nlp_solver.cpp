#include "solver/nlp_solver.h"

#include "solver/ipopt_nlp_solver.h"
#include "solver/stage_ipm_nlp_solver.h"

namespace stsopt::solver {

std::unique_ptr<NlpSolver> MakeNlpSolver(Backend backend,
                                         const std::map<std::string, std::string>& ipopt_options,
                                         std::string* error) {
  if (backend != Backend::kStageIpm)
    return std::make_unique<IpoptNlpSolver>(backend, ipopt_options);
  if (!ipopt_options.empty()) {
    if (error != nullptr)
      *error = "ipopt_options: the stage-ipm backend is not IPOPT and takes none";
    return nullptr;
  }
  return std::make_unique<StageIpmNlpSolver>();
}

}  // namespace stsopt::solver
