#include "pareto/chain_runner.h"

#include <algorithm>

namespace stsopt::pareto {
namespace {

void CopyResult(const Solution& solution, ParetoPoint* point) {
  const SolveSummary& summary = solution.summary;
  point->status = summary.status;
  point->solver_status = summary.solver_status;
  point->message = summary.message;
  point->objective = summary.objective;
  point->iterations = summary.iterations;
  point->final_time = solution.final_time;
  point->energy_trolley = solution.energy_trolley;
  point->energy_hoist = solution.energy_hoist;
  point->energy_auxiliary = solution.energy_auxiliary;
  point->energy_storage = solution.storage.energy;
}

}  // namespace

void RunChain(const Scenario& scenario, const std::vector<double>& alphas, const Chain& chain,
              const ParetoOptions& options, const ChainCallback& callback) {
  SolveOptions warm_options = options.solve;
  warm_options.max_iterations = std::min(options.solve.max_iterations, options.warm_max_iterations);
  // The converged iterate of each step, empty when the step failed.
  std::vector<NlpIterate> iterates(chain.steps.size());
  for (size_t s = 0; s < chain.steps.size(); ++s) {
    const ChainStep& step = chain.steps[s];
    Scenario problem = scenario;
    problem.alpha = alphas[step.alpha_index];

    // The nearest converged step this one continues from.
    int source = step.continues_from;
    while (source >= 0 && iterates[source].empty()) source = chain.steps[source].continues_from;

    ParetoPoint point;
    point.alpha = problem.alpha;
    Solution solution;
    if (options.continuation && source >= 0) {
      solution = Solve(problem, warm_options, &iterates[source]);
      point.start = StartKind::kWarm;
      point.warm_start_alpha = alphas[chain.steps[source].alpha_index];
      point.wall_time = solution.summary.wall_time;
      if (!solution.summary.converged()) {
        point.warm_iterations = solution.summary.iterations;
        solution = Solve(problem, options.solve);
        point.start = StartKind::kColdAfterWarm;
        point.wall_time += solution.summary.wall_time;
      }
    } else {
      solution = Solve(problem, options.solve);
      point.start = StartKind::kCold;
      point.wall_time = solution.summary.wall_time;
    }
    CopyResult(solution, &point);
    callback(step.alpha_index, point, solution);
    if (solution.summary.converged()) iterates[s] = solution.iterate;
  }
}

}  // namespace stsopt::pareto
