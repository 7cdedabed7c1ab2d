// Solving one continuation chain of a sweep, in the calling process.
#pragma once

#include <functional>
#include <vector>

#include "pareto/continuation_chains.h"
#include "stsopt/pareto.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt::pareto {

// Called after each alpha with its index in `alphas`, its point and the solution it came from.
using ChainCallback =
    std::function<void(int alpha_index, const ParetoPoint& point, const Solution& solution)>;

// Solves the chain's alphas in order. With `continuation`, each starts from the nearest
// converged step before it in the chain (primal and dual) and is retried cold when that
// fails; without, or when no earlier step converged, it starts cold.
// Uses options.continuation, warm_max_iterations and solve.
void RunChain(const Scenario& scenario, const std::vector<double>& alphas, const Chain& chain,
              const ParetoOptions& options, const ChainCallback& callback);

}  // namespace stsopt::pareto
