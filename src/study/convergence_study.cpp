// The convergence study: every discretization solved (in worker processes when jobs > 1, each
// case independent of the others) and verified.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "pareto/point_json.h"
#include "util/worker_processes.h"
#include "stsopt/convergence.h"
#include "util/format.h"

namespace stsopt {
namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

ConvergenceCase SolveCase(const Scenario& base, const Discretization& discretization,
                          const SolveOptions& options) {
  Scenario scenario = base;
  scenario.discretization = discretization;
  ConvergenceCase result;
  result.discretization = discretization;
  const Solution solution = Solve(scenario, options);
  result.status = solution.summary.status;
  result.solver_status = solution.summary.solver_status;
  result.objective = solution.summary.objective;
  result.iterations = solution.summary.iterations;
  result.wall_time = solution.summary.wall_time;
  result.final_time = solution.final_time;
  result.energy_estimate = solution.energy_total();
  if (result.converged()) {
    result.verification = Verify(solution);
    result.energy_true = result.verification.polynomial_energy;
    result.energy_replay = result.verification.open_loop.energy;
  }
  return result;
}

// What a worker sends back: the numbers of the case; the verification goes whole.
pareto::Json CaseToJson(const ConvergenceCase& c) {
  const Verification& v = c.verification;
  return {
      {"status", ToString(c.status)},
      {"solver_status", c.solver_status},
      {"objective", c.objective},
      {"final_time", c.final_time},
      {"energy_estimate", c.energy_estimate},
      {"energy_true", c.energy_true},
      {"energy_replay", c.energy_replay},
      {"iterations", c.iterations},
      {"wall_time", c.wall_time},
      {"verification",
       {{"replayed", v.open_loop.replayed},
        {"hits_stack", v.open_loop.hits_stack},
        {"reason", v.reason},
        {"end",
         {v.open_loop.end_position_error, v.open_loop.end_speed_error, v.open_loop.end_depth_error,
          v.open_loop.end_depth_rate_error, v.open_loop.end_rope_error,
          v.open_loop.end_rope_rate_error, v.open_loop.end_sway_error,
          v.open_loop.end_sway_rate_error}},
        {"replay_clearance", {v.open_loop.clearance, v.open_loop.clearance_x}},
        {"polynomial_clearance", {v.polynomial_clearance, v.polynomial_clearance_x}},
        {"violations",
         {v.open_loop.rope_violation, v.open_loop.sway_violation, v.open_loop.min_depth_violation}},
        {"energies", {v.epigraph_energy, v.polynomial_energy, v.open_loop.energy}},
        {"max_collocation_defect", v.max_collocation_defect},
        // What verified() reads of the drive replay, so that it survives the pipe.
        {"drive",
         {v.drive.measures.replayed, v.drive.measures.hits_stack, v.drive.keeps_limits}},
        {"resolution",
         {v.resolution.interval, v.resolution.duration, v.resolution.rope, v.resolution.period}},
        {"objective_gap", v.objective_gap}}}};
}

ConvergenceCase CaseFromJson(const pareto::Json& json, const Discretization& discretization) {
  ConvergenceCase c;
  c.discretization = discretization;
  c.status = pareto::StatusFromJson(json.at("status"));
  c.solver_status = json.at("solver_status").get<std::string>();
  c.objective = json.at("objective").get<double>();
  c.final_time = json.at("final_time").get<double>();
  c.energy_estimate = json.at("energy_estimate").get<double>();
  c.energy_true = json.at("energy_true").get<double>();
  c.energy_replay = json.at("energy_replay").get<double>();
  c.iterations = json.at("iterations").get<int>();
  c.wall_time = json.at("wall_time").get<double>();
  const pareto::Json& j = json.at("verification");
  Verification& v = c.verification;
  v.open_loop.replayed = j.at("replayed").get<bool>();
  v.open_loop.hits_stack = j.at("hits_stack").get<bool>();
  v.reason = j.at("reason").get<std::string>();
  const auto end = j.at("end").get<std::vector<double>>();
  v.open_loop.end_position_error = end.at(0), v.open_loop.end_speed_error = end.at(1),
  v.open_loop.end_depth_error = end.at(2);
  v.open_loop.end_depth_rate_error = end.at(3), v.open_loop.end_rope_error = end.at(4);
  v.open_loop.end_rope_rate_error = end.at(5), v.open_loop.end_sway_error = end.at(6);
  v.open_loop.end_sway_rate_error = end.at(7);
  const auto replay = j.at("replay_clearance").get<std::vector<double>>();
  v.open_loop.clearance = replay.at(0), v.open_loop.clearance_x = replay.at(1);
  const auto polynomial = j.at("polynomial_clearance").get<std::vector<double>>();
  v.polynomial_clearance = polynomial.at(0), v.polynomial_clearance_x = polynomial.at(1);
  const auto violations = j.at("violations").get<std::vector<double>>();
  v.open_loop.rope_violation = violations.at(0), v.open_loop.sway_violation = violations.at(1);
  v.open_loop.min_depth_violation = violations.at(2);
  const auto energies = j.at("energies").get<std::vector<double>>();
  v.epigraph_energy = energies.at(0), v.polynomial_energy = energies.at(1);
  v.open_loop.energy = energies.at(2);
  v.max_collocation_defect = j.at("max_collocation_defect").get<double>();
  const auto drive = j.at("drive").get<std::vector<bool>>();
  v.drive.measures.replayed = drive.at(0), v.drive.measures.hits_stack = drive.at(1);
  v.drive.keeps_limits = drive.at(2);
  const auto resolution = j.at("resolution").get<std::vector<double>>();
  v.resolution.interval = static_cast<int>(resolution.at(0));
  v.resolution.duration = resolution.at(1), v.resolution.rope = resolution.at(2);
  v.resolution.period = resolution.at(3);
  v.objective_gap = j.at("objective_gap").get<double>();
  return c;
}

}  // namespace

double ConvergenceCase::overestimate_percent() const {
  return energy_true != 0.0 ? 100.0 * (energy_estimate - energy_true) / std::fabs(energy_true)
                            : 0.0;
}

double ConvergenceCase::end_length_error() const {
  const Verification& v = verification;
  return std::max({std::fabs(v.open_loop.end_position_error),
                   std::fabs(v.open_loop.end_depth_error), std::fabs(v.open_loop.end_rope_error)});
}

double ConvergenceCase::end_speed_error() const {
  const Verification& v = verification;
  return std::max({std::fabs(v.open_loop.end_speed_error),
                   std::fabs(v.open_loop.end_depth_rate_error),
                   std::fabs(v.open_loop.end_rope_rate_error)});
}

bool ConvergenceOptions::IsValid(std::string* error) const {
  if (!std::isfinite(alpha) || !(alpha > 0.0) || alpha > 1.0)
    return Fail(error, util::Format("alpha: %g is outside (0, 1]", alpha));
  if (intervals.empty()) return Fail(error, "intervals: the list is empty");
  if (degrees.empty()) return Fail(error, "degrees: the list is empty");
  if (aux_degrees.empty()) return Fail(error, "aux_degrees: the list is empty");
  if (grids.empty()) return Fail(error, "grids: the list is empty");
  for (const std::string& grid : grids) {
    if (grid != kUniformGrid && grid != kGradedGrid)
      return Fail(error, "grids: '" + grid + "' is not one of uniform, graded");
  }
  const auto unique = [](auto list) {
    std::sort(list.begin(), list.end());
    return std::adjacent_find(list.begin(), list.end()) == list.end();
  };
  if (!unique(intervals)) return Fail(error, "intervals: a value is given twice");
  if (!unique(degrees)) return Fail(error, "degrees: a value is given twice");
  if (!unique(aux_degrees)) return Fail(error, "aux_degrees: a value is given twice");
  if (!unique(grids)) return Fail(error, "grids: a value is given twice");
  if (jobs < 1) return Fail(error, util::Format("jobs: must be >= 1 (got %d)", jobs));
  std::string solve_error;
  if (!solve.IsValid(&solve_error)) return Fail(error, "solve." + solve_error);
  return true;
}

ConvergenceStudy RunConvergenceStudy(const Scenario& scenario, const ConvergenceOptions& options,
                                     std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  ConvergenceStudy study;
  study.scenario = scenario;
  study.scenario.alpha = options.alpha;
  if (!options.IsValid(error)) return study;

  // Every combination, each checked as a scenario (e.g. N within limits) before any solve.
  std::vector<Discretization> discretizations;
  for (const std::string& grid : options.grids)
    for (int degree : options.degrees)
      for (int aux_degree : options.aux_degrees)
        for (int intervals : options.intervals) {
          Discretization d = scenario.discretization;
          d.grid = grid, d.degree = degree, d.aux_degree = aux_degree, d.intervals = intervals;
          Scenario check = study.scenario;
          check.discretization = d;
          std::string scenario_error;
          if (!check.IsValid(&scenario_error)) {
            Fail(error, scenario_error);
            return study;
          }
          discretizations.push_back(d);
        }

  const int count = static_cast<int>(discretizations.size());
  study.cases.resize(count);
  int done = 0;
  std::vector<bool> recorded(count, false);
  const auto record = [&](int index, ConvergenceCase result) {
    if (recorded[index]) return;  // a worker that failed after it had answered
    recorded[index] = true;
    study.cases[index] = std::move(result);
    if (options.progress) options.progress(++done, count);
  };
  if (options.jobs == 1) {
    for (int i = 0; i < count; ++i)
      record(i, SolveCase(study.scenario, discretizations[i], options.solve));
  } else {
    util::WorkerCallbacks callbacks;
    callbacks.run = [&](int task, const util::Emit& emit) {
      emit(CaseToJson(SolveCase(study.scenario, discretizations[task], options.solve)));
    };
    callbacks.on_message = [&](int task, const pareto::Json& message) {
      record(task, CaseFromJson(message, discretizations[task]));
    };
    callbacks.on_failure = [&](int task, const std::string& failure) {
      ConvergenceCase failed;
      failed.discretization = discretizations[task];
      failed.solver_status = "Worker_Failed";
      failed.verification.reason = failure;
      record(task, failed);
    };
    util::RunInWorkerProcesses(count, std::min(options.jobs, count), callbacks);
  }
  study.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return study;
}

}  // namespace stsopt
