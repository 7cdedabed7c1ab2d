// Our own interior point method (Backend::kStageIpm, ip_algorithm/ip_solver.h) as an NlpSolver.
#pragma once

#include "solver/nlp_solver.h"

namespace stsopt::solver {

class StageIpmNlpSolver : public NlpSolver {
 public:
  nlp::SolverResult Solve(const nlp::Problem& problem, const nlp::SolverSettings& settings,
                          const NlpIterate* warm_start) const override;
};

}  // namespace stsopt::solver
