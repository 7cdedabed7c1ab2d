// Solving a bay's legs at each alpha, in this process or in worker processes (README, "Bay
// plans").
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "bay/leg_key.h"
#include "bay/leg_outcome_json.h"
#include "bay/plan_totals.h"
#include "bay/shard.h"
#include "bay/target_rate.h"
#include "stsopt/leg_journal.h"
#include "stsopt/plan.h"
#include "stsopt/pareto.h"
#include "stsopt/verify.h"
#include "util/format.h"
#include "util/sha256.h"
#include "util/worker_processes.h"
#include "validation_messages.h"

namespace stsopt {
namespace {

using Json = util::Json;
using validation::Fail;

using bay::LegOutcomeFromJson;
using bay::LegOutcomeToJson;
using bay::UnsolvedLeg;

// One cold solve, verified as `stsopt solve` verifies.
LegResult SolveLeg(const BayLeg& leg, double alpha, const PlanOptions& options) {
  Scenario scenario = leg.scenario;
  scenario.alpha = alpha;
  const Solution solution = Solve(scenario, options.solve);
  LegResult result = UnsolvedLeg(leg, alpha);
  result.status = solution.summary.status;
  result.solver_status = solution.summary.solver_status;
  result.message = solution.summary.message;
  result.iterations = solution.summary.iterations;
  result.wall_time = solution.summary.wall_time;
  if (!solution.summary.converged()) return result;
  result.time = solution.final_time;
  result.energy = solution.energy_total();
  result.peak_power = solution.power_peaks.grid;
  for (const TrajectoryPoint& point : solution.trajectory)
    result.path.push_back({point.x_p, scenario.rail_height - point.y_p});
  if (options.verify) {
    const Verification verification = Verify(solution);
    result.verified = verification.verified();
    result.not_verified = verification.reason;
  }
  return result;
}

// The journal could not take a leg: the run stops (PlanBay reports it) rather than go on
// solving what a rerun could not find.
struct JournalFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace

bool PlanOptions::IsValid(std::string* error) const {
  if (!AlphasAreValid(alphas, error)) return false;
  if (jobs < 1) return Fail(error, util::Format("jobs: must be >= 1 (got %d)", jobs));
  if (target_moves_per_hour &&
      !(std::isfinite(*target_moves_per_hour) && *target_moves_per_hour > 0.0)) {
    return Fail(error, util::Format("target-moves-per-hour: must be a finite rate > 0 moves "
                                    "per hour (got %g)", *target_moves_per_hour));
  }
  if (target_bisections < 0 || target_bisections > 10) {
    return Fail(error, util::Format("target-bisections: must be in 0..10 (got %d)",
                                    target_bisections));
  }
  if (!shard.IsValid(error)) return false;
  if (!shard.whole() && target_moves_per_hour) {
    return Fail(error, "shard: cannot be combined with --target-moves-per-hour: its bisection "
                       "needs every leg at each alpha it tries; shard a plan over --alphas and "
                       "pick the alpha from the merged summary.md");
  }
  std::string solve_error;
  if (!solve.IsValid(&solve_error)) return Fail(error, "solve." + solve_error);
  return true;
}

int BayPlan::converged_count() const {
  return static_cast<int>(
      std::count_if(legs.begin(), legs.end(), [](const LegResult& l) { return l.converged(); }));
}

int BayPlan::verified_count() const {
  return static_cast<int>(
      std::count_if(legs.begin(), legs.end(), [](const LegResult& l) { return l.verified; }));
}

namespace {

// One leg at one alpha, as the plan orders them.
struct Task {
  int leg = 0;       // index into PlanLegs' list
  double alpha = 0.0;
  int index = 0;     // in the whole plan: bay::TaskIndex
  std::string key;   // LegKey
};

std::vector<Task> TasksAt(const std::vector<BayLeg>& legs, double alpha, int alpha_index,
                          const PlanOptions& options) {
  std::vector<Task> tasks;
  const int leg_count = static_cast<int>(legs.size());
  for (int leg = 0; leg < leg_count; ++leg) {
    Scenario scenario = legs[leg].scenario;
    scenario.alpha = alpha;
    tasks.push_back({leg, alpha, bay::TaskIndex(alpha_index, leg, leg_count),
                     bay::LegKey(scenario, options)});
  }
  return tasks;
}

// Solves `tasks` (those the journal does not hold) and returns their results in the tasks'
// order. *done counts the finished legs across calls, `total` is what the plan knows of.
std::vector<LegResult> SolveTasks(const std::vector<BayLeg>& legs, const std::vector<Task>& tasks,
                                  int jobs, const PlanOptions& options, BayPlan* plan,
                                  int* done_count, int total) {
  const int count = static_cast<int>(tasks.size());
  std::vector<LegResult> results(count);
  std::vector<bool> done(count, false);
  const auto report = [&](int i) {
    done[i] = true;
    ++*done_count;
    if (options.progress) options.progress(results[i], *done_count, total);
  };
  const auto record = [&](int i, const LegResult& result) {
    results[i] = result;
    ++plan->solved;
    std::string journal_error;
    if (options.journal != nullptr && Journalled(result) &&
        !options.journal->Append(tasks[i].key, result, &journal_error)) {
      throw JournalFailure(journal_error);
    }
    report(i);
  };
  std::vector<int> pending;
  for (int i = 0; i < count; ++i) {
    results[i] = UnsolvedLeg(legs[tasks[i].leg], tasks[i].alpha);
    if (options.journal != nullptr && options.journal->Find(tasks[i].key, &results[i])) {
      ++plan->from_journal;
      report(i);
    } else {
      pending.push_back(i);
    }
  }
  const int pending_count = static_cast<int>(pending.size());
  const auto leg_of = [&](int p) -> const BayLeg& { return legs[tasks[pending[p]].leg]; };
  const auto alpha_of = [&](int p) { return tasks[pending[p]].alpha; };
  if (std::min(jobs, pending_count) <= 1) {
    for (int p = 0; p < pending_count; ++p)
      record(pending[p], SolveLeg(leg_of(p), alpha_of(p), options));
  } else {
    util::WorkerCallbacks callbacks;
    callbacks.run = [&](int p, const util::Emit& emit) {
      emit(LegOutcomeToJson(SolveLeg(leg_of(p), alpha_of(p), options)));
    };
    callbacks.on_message = [&](int p, const Json& message) {
      if (done[pending[p]]) throw std::runtime_error("a leg reported twice");
      record(pending[p], LegOutcomeFromJson(UnsolvedLeg(leg_of(p), alpha_of(p)), message));
    };
    callbacks.on_failure = [&](int p, const std::string& failure) {
      if (done[pending[p]]) return;
      LegResult result = UnsolvedLeg(leg_of(p), alpha_of(p));
      result.status = SolveStatus::kFailed;
      result.solver_status = "Worker_Failed";
      result.message = failure;
      record(pending[p], result);
    };
    util::RunInWorkerProcesses(pending_count, std::min(jobs, pending_count), callbacks);
  }
  return results;
}

}  // namespace

BayPlan PlanBay(const Bay& bay, const PlanOptions& options, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  BayPlan plan;
  plan.bay = bay.name;
  plan.verify = options.verify;
  plan.shard = options.shard;
  std::vector<BayLeg> legs;
  if (!options.IsValid(error) || !PlanLegs(bay, &legs, error)) return plan;
  plan.moves = legs.back().move + 1;
  plan.legs_per_alpha = static_cast<int>(legs.size());
  plan.alphas = options.alphas.empty() ? std::vector<double>{bay.alpha} : options.alphas;
  std::sort(plan.alphas.begin(), plan.alphas.end());

  // Every task of the whole plan, then this shard's part of them.
  std::vector<Task> tasks;
  std::string keys;
  for (size_t a = 0; a < plan.alphas.size(); ++a) {
    for (Task& task : TasksAt(legs, plan.alphas[a], static_cast<int>(a), options)) {
      keys += task.key + "\n";
      if (bay::ShardOfLeg(static_cast<int>(a), legs[task.leg].move, plan.moves,
                          options.shard.count) == options.shard.index)
        tasks.push_back(std::move(task));
    }
  }
  plan.plan_key = util::Sha256Hex(keys);
  for (const Task& task : tasks) plan.tasks.push_back(task.index);

  const int leg_count = static_cast<int>(legs.size());
  int total = static_cast<int>(tasks.size());
  plan.jobs_asked = options.jobs;
  plan.jobs = std::max(1, std::min(options.jobs, total));
  int done_count = 0;
  try {
    plan.legs = SolveTasks(legs, tasks, plan.jobs, options, &plan, &done_count, total);
    if (plan.shard.whole()) bay::UpdatePlanTotals(&plan);
    if (options.target_moves_per_hour) {
      const double target = *options.target_moves_per_hour;
      std::vector<double> bisected;
      for (int step = 0; step < options.target_bisections; ++step) {
        const std::optional<double> alpha = bay::NextTargetAlpha(plan.totals, target);
        if (!alpha) break;
        total += leg_count;
        const std::vector<Task> more_tasks =
            TasksAt(legs, *alpha, static_cast<int>(plan.alphas.size()), options);
        std::vector<LegResult> more =
            SolveTasks(legs, more_tasks, plan.jobs, options, &plan, &done_count, total);
        plan.legs.insert(plan.legs.end(), more.begin(), more.end());
        plan.alphas.push_back(*alpha);
        bisected.push_back(*alpha);
        bay::UpdatePlanTotals(&plan);
      }
      plan.target = bay::ChooseTarget(plan.totals, target);
      plan.target->bisected = std::move(bisected);
    }
  } catch (const JournalFailure& failure) {
    plan.journal_error = failure.what();
    plan.legs.clear();
    if (error != nullptr) *error = plan.journal_error;
    return plan;
  }
  plan.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

}  // namespace stsopt
