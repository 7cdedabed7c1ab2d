// Solving a bay's legs at each alpha, in this process or in worker processes (README, "Bay
// plans").
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "bay/target_rate.h"
#include "pareto/point_json.h"
#include "stsopt/plan.h"
#include "stsopt/pareto.h"
#include "stsopt/verify.h"
#include "util/format.h"
#include "util/worker_processes.h"
#include "validation_messages.h"

namespace stsopt {
namespace {

using Json = util::Json;
using validation::Fail;

// What a leg is before it is solved: the fields a failed worker still reports.
LegResult Unsolved(const BayLeg& leg, double alpha) {
  LegResult result;
  result.move = leg.move;
  result.kind = leg.kind;
  result.box = leg.box;
  result.payload_mass = leg.payload_mass;
  result.from = PlaceName(leg.from);
  result.to = PlaceName(leg.to);
  result.alpha = alpha;
  return result;
}

// One cold solve, verified as `stsopt solve` verifies.
LegResult SolveLeg(const BayLeg& leg, double alpha, const PlanOptions& options) {
  Scenario scenario = leg.scenario;
  scenario.alpha = alpha;
  const Solution solution = Solve(scenario, options.solve);
  LegResult result = Unsolved(leg, alpha);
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

// A worker's result as a message (doubles read back exactly).
Json ResultToJson(const LegResult& r) {
  return Json{{"status", ToString(r.status)}, {"solver_status", r.solver_status},
              {"message", r.message},         {"verified", r.verified},
              {"not_verified", r.not_verified}, {"time", r.time},
              {"energy", r.energy},           {"peak_power", r.peak_power},
              {"iterations", r.iterations},   {"wall_time", r.wall_time},
              {"path", r.path}};
}

// The leg's own fields are this process's; only the solve's outcome crosses.
LegResult ResultFromJson(LegResult result, const Json& json) {
  result.status = pareto::StatusFromJson(json.at("status"));
  result.solver_status = json.at("solver_status").get<std::string>();
  result.message = json.at("message").get<std::string>();
  result.verified = json.at("verified").get<bool>();
  result.not_verified = json.at("not_verified").get<std::string>();
  result.time = json.at("time").get<double>();
  result.energy = json.at("energy").get<double>();
  result.peak_power = json.at("peak_power").get<double>();
  result.iterations = json.at("iterations").get<int>();
  result.wall_time = json.at("wall_time").get<double>();
  result.path = json.at("path").get<std::vector<std::array<double, 2>>>();
  return result;
}


PlanTotals TotalsOf(const std::vector<LegResult>& legs, double alpha, int moves) {
  PlanTotals totals;
  totals.alpha = alpha;
  for (const LegResult& leg : legs) {
    if (leg.alpha != alpha) continue;
    ++totals.legs;
    if (!leg.converged()) continue;
    ++totals.converged;
    if (leg.verified) ++totals.verified;
    totals.time += leg.time;
    totals.energy += leg.energy;
    totals.peak_power = std::max(totals.peak_power, leg.peak_power);
  }
  if (totals.time > 0.0) totals.moves_per_hour = moves * 3600.0 / totals.time;
  totals.energy_per_move = totals.energy / moves;
  return totals;
}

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

// Every leg at each of `alphas`: the results, for each alpha (in that order) every leg in
// order. *done counts the finished solves across calls, `total` is what the plan knows of.
std::vector<LegResult> SolveAlphas(const std::vector<BayLeg>& legs,
                                   const std::vector<double>& alphas, int jobs,
                                   const PlanOptions& options, int* done_count, int total) {
  const int leg_count = static_cast<int>(legs.size());
  const int tasks = leg_count * static_cast<int>(alphas.size());
  // Task t: leg t mod legs at alpha t / legs, so the results come in the files' order.
  const auto leg_of = [&](int task) -> const BayLeg& { return legs[task % leg_count]; };
  const auto alpha_of = [&](int task) { return alphas[task / leg_count]; };
  std::vector<LegResult> results(tasks);
  std::vector<bool> done(tasks, false);
  const auto record = [&](int task, const LegResult& result) {
    results[task] = result;
    done[task] = true;
    ++*done_count;
    if (options.progress) options.progress(result, *done_count, total);
  };
  if (std::min(jobs, tasks) <= 1) {
    for (int task = 0; task < tasks; ++task)
      record(task, SolveLeg(leg_of(task), alpha_of(task), options));
  } else {
    util::WorkerCallbacks callbacks;
    callbacks.run = [&](int task, const util::Emit& emit) {
      emit(ResultToJson(SolveLeg(leg_of(task), alpha_of(task), options)));
    };
    callbacks.on_message = [&](int task, const Json& message) {
      if (done[task]) throw std::runtime_error("a leg reported twice");
      record(task, ResultFromJson(Unsolved(leg_of(task), alpha_of(task)), message));
    };
    callbacks.on_failure = [&](int task, const std::string& failure) {
      if (done[task]) return;
      LegResult result = Unsolved(leg_of(task), alpha_of(task));
      result.status = SolveStatus::kFailed;
      result.solver_status = "Worker_Failed";
      result.message = failure;
      record(task, result);
    };
    util::RunInWorkerProcesses(tasks, std::min(jobs, tasks), callbacks);
  }
  return results;
}

void UpdateTotals(BayPlan* plan) {
  // Stable: each alpha's legs keep their order.
  std::stable_sort(plan->legs.begin(), plan->legs.end(),
                   [](const LegResult& a, const LegResult& b) { return a.alpha < b.alpha; });
  std::sort(plan->alphas.begin(), plan->alphas.end());
  plan->totals.clear();
  for (double alpha : plan->alphas)
    plan->totals.push_back(TotalsOf(plan->legs, alpha, plan->moves));
}

}  // namespace

BayPlan PlanBay(const Bay& bay, const PlanOptions& options, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  BayPlan plan;
  plan.bay = bay.name;
  plan.verify = options.verify;
  std::vector<BayLeg> legs;
  if (!options.IsValid(error) || !PlanLegs(bay, &legs, error)) return plan;
  plan.moves = legs.back().move + 1;
  plan.alphas = options.alphas.empty() ? std::vector<double>{bay.alpha} : options.alphas;
  std::sort(plan.alphas.begin(), plan.alphas.end());

  const int leg_count = static_cast<int>(legs.size());
  int total = leg_count * static_cast<int>(plan.alphas.size());
  plan.jobs = std::max(1, std::min(options.jobs, total));
  int done_count = 0;
  plan.legs = SolveAlphas(legs, plan.alphas, plan.jobs, options, &done_count, total);
  UpdateTotals(&plan);
  if (options.target_moves_per_hour) {
    const double target = *options.target_moves_per_hour;
    std::vector<double> bisected;
    for (int step = 0; step < options.target_bisections; ++step) {
      const std::optional<double> alpha = bay::NextTargetAlpha(plan.totals, target);
      if (!alpha) break;
      total += leg_count;
      std::vector<LegResult> more =
          SolveAlphas(legs, {*alpha}, plan.jobs, options, &done_count, total);
      plan.legs.insert(plan.legs.end(), more.begin(), more.end());
      plan.alphas.push_back(*alpha);
      bisected.push_back(*alpha);
      UpdateTotals(&plan);
    }
    plan.target = bay::ChooseTarget(plan.totals, target);
    plan.target->bisected = std::move(bisected);
  }
  plan.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

}  // namespace stsopt
