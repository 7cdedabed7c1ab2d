// IPOPT as an NlpSolver: a cold start that IPOPT gives up on is retried once
// (ipopt_cold_retry.cpp); the KKT solver and the expert options are IPOPT's alone.
#pragma once

#include <map>
#include <string>
#include <utility>

#include "solver/nlp_solver.h"
#include "stsopt/solve.h"

namespace stsopt::solver {

class IpoptNlpSolver : public NlpSolver {
 public:
  // `kkt`: ipopt-mumps, ipopt-ldl or ipopt-stage (kkt_backend.h); `options`: expert options,
  // applied last.
  IpoptNlpSolver(Backend kkt, std::map<std::string, std::string> options)
      : kkt_(kkt), options_(std::move(options)) {}
  nlp::SolverResult Solve(const nlp::Problem& problem, const nlp::SolverSettings& settings,
                          const NlpIterate* warm_start) const override;

 private:
  Backend kkt_;
  std::map<std::string, std::string> options_;
};

}  // namespace stsopt::solver
