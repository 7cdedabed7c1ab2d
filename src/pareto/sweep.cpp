// Sweeping alpha: options, the continuation chains, in this process or in worker processes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "pareto/chain_runner.h"
#include "pareto/continuation_chains.h"
#include "pareto/point_json.h"
#include "util/worker_processes.h"
#include "stsopt/pareto.h"
#include "util/format.h"

namespace stsopt {
namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

int IndexOf(const std::vector<double>& sorted_alphas, double alpha) {
  for (size_t i = 0; i < sorted_alphas.size(); ++i)
    if (std::fabs(sorted_alphas[i] - alpha) <= 1e-9) return static_cast<int>(i);
  return -1;
}

}  // namespace

bool AlphasAreValid(const std::vector<double>& alphas, std::string* error) {
  for (double alpha : alphas) {
    if (!std::isfinite(alpha) || !(alpha > 0.0) || alpha > 1.0)
      return Fail(error, util::Format("alphas: %g is outside (0, 1]", alpha));
  }
  std::vector<double> sorted = alphas;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i] - sorted[i - 1] <= 1e-9)
      return Fail(error, util::Format("alphas: %g is given twice", sorted[i]));
  }
  return true;
}

bool ParetoOptions::IsValid(std::string* error) const {
  if (alphas.empty()) return Fail(error, "alphas: the list is empty");
  if (!AlphasAreValid(alphas, error)) return false;
  std::vector<double> sorted = alphas;
  std::sort(sorted.begin(), sorted.end());
  std::set<std::string> labels;
  for (double alpha : highlight) {
    if (IndexOf(sorted, alpha) < 0)
      return Fail(error, util::Format("highlight: %g is not one of the alphas", alpha));
    if (!labels.insert(AlphaLabel(alpha)).second)
      return Fail(error, util::Format("highlight: %g is given twice", alpha));
  }
  if (jobs < 1) return Fail(error, util::Format("jobs: must be >= 1 (got %d)", jobs));
  if (warm_max_iterations < 1)
    return Fail(error, util::Format("warm_max_iterations: must be >= 1 (got %d)",
                                    warm_max_iterations));
  if (chain_length < 1)
    return Fail(error, util::Format("chain_length: must be >= 1 (got %d)", chain_length));
  std::string solve_error;
  if (!solve.IsValid(&solve_error)) return Fail(error, "solve." + solve_error);
  return true;
}

int ParetoOptions::PlannedChains() const {
  return static_cast<int>(
      pareto::PlanChains(static_cast<int>(alphas.size()), PlannedChainLength()).size());
}

int ParetoOptions::PlannedChainLength() const { return continuation ? chain_length : 1; }

int ParetoOptions::PlannedColdStarts() const {
  return continuation ? PlannedChains() : static_cast<int>(alphas.size());
}

int ParetoOptions::PlannedWorkers() const { return std::max(std::min(jobs, PlannedChains()), 1); }

ParetoFront SweepParetoFront(const Scenario& scenario, const ParetoOptions& options,
                             std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  ParetoFront front;
  front.scenario = scenario;
  std::string scenario_error;
  if (!scenario.IsValid(&scenario_error)) {
    Fail(error, scenario_error);
    return front;
  }
  if (!options.IsValid(error)) return front;

  std::vector<double> alphas = options.alphas;
  std::sort(alphas.begin(), alphas.end());
  const int count = static_cast<int>(alphas.size());
  std::set<int> highlighted;
  for (double alpha : options.highlight) highlighted.insert(IndexOf(alphas, alpha));

  const std::vector<pareto::Chain> chains = pareto::PlanChains(count, options.PlannedChainLength());
  front.chains = static_cast<int>(chains.size());
  front.jobs = options.PlannedWorkers();

  std::vector<ParetoPoint> points(count);
  std::vector<bool> done(count, false);
  std::map<int, Solution> kept;  // highlighted solutions by alpha index
  int done_count = 0;
  auto record = [&](int index, const ParetoPoint& point) {
    points[index] = point;
    done[index] = true;
    ++done_count;
    if (options.progress) options.progress(point, done_count, count);
  };

  if (front.jobs == 1) {
    for (const pareto::Chain& chain : chains) {
      pareto::RunChain(scenario, alphas, chain, options,
                       [&](int index, const ParetoPoint& point, const Solution& solution) {
                         if (highlighted.count(index)) kept[index] = solution;
                         record(index, point);
                       });
    }
  } else {
    util::WorkerCallbacks callbacks;
    callbacks.run = [&](int task, const util::Emit& emit) {
      pareto::RunChain(scenario, alphas, chains[task], options,
                       [&](int index, const ParetoPoint& point, const Solution& solution) {
                         pareto::Json message{{"alpha_index", index},
                                              {"point", pareto::PointToJson(point)}};
                         if (highlighted.count(index) && !solution.iterate.empty()) {
                           message["summary"] = pareto::SummaryToJson(solution.summary);
                           message["iterate"] = pareto::IterateToJson(solution.iterate);
                         }
                         emit(message);
                       });
    };
    callbacks.on_message = [&](int, const pareto::Json& message) {
      const int index = message.at("alpha_index").get<int>();
      if (index < 0 || index >= count || done[index])
        throw std::runtime_error("alpha index out of range or repeated");
      const ParetoPoint point = pareto::PointFromJson(message.at("point"));
      if (message.contains("iterate")) {
        Scenario solved = scenario;
        solved.alpha = alphas[index];
        kept[index] = SolutionFromIterate(solved, pareto::SummaryFromJson(message["summary"]),
                                          pareto::IterateFromJson(message["iterate"]));
      }
      record(index, point);
    };
    callbacks.on_failure = [&](int task, const std::string& failure) {
      for (const pareto::ChainStep& step : chains[task].steps) {
        if (done[step.alpha_index]) continue;
        ParetoPoint point;
        point.alpha = alphas[step.alpha_index];
        point.status = SolveStatus::kFailed;
        point.solver_status = "Worker_Failed";
        point.message = failure;
        record(step.alpha_index, point);
      }
    };
    util::RunInWorkerProcesses(front.chains, front.jobs, callbacks);
  }

  MarkDominated(&points);
  front.points = std::move(points);
  for (double alpha : options.highlight) {
    const int index = IndexOf(alphas, alpha);
    auto found = kept.find(index);
    if (found != kept.end()) {
      front.highlighted.push_back(found->second);
    } else {  // failed without an iterate: keep the status so the caller can say so
      Solution missing;
      missing.scenario = scenario;
      missing.scenario.alpha = alphas[index];
      missing.summary.status = front.points[index].status;
      missing.summary.solver_status = front.points[index].solver_status;
      missing.summary.message = front.points[index].message;
      front.highlighted.push_back(missing);
    }
  }
  if (options.verify) {
    for (const Solution& s : front.highlighted) {
      Verification verification;
      Replay drive_replay;
      if (s.summary.converged()) verification = Verify(s, {}, &drive_replay);
      front.verifications.push_back(verification);
      front.drive_replays.push_back(std::move(drive_replay));
    }
  }
  front.tradeoffs = ComputeTradeoffs(front.points, options.highlight);
  front.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return front;
}

}  // namespace stsopt
