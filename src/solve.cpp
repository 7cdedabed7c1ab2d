#include "stsopt/solve.h"

#include <chrono>
#include <memory>
#include <string>

#include "failure_advice.h"
#include "nlp/scaled_problem.h"
#include "stsopt/problem_size_estimate.h"
#include "solver/nlp_solver.h"
#include "transcription/collocation_problem.h"
#include "transcription/energy_breakdown.h"
#include "transcription/interval_duration_rows.h"
#include "transcription/resolution_bound.h"
#include "transcription/storage_outcome.h"
#include "transcription/solver_frame.h"

namespace stsopt {
namespace {

// The iterate stays in the solver's frame; the trajectory is turned into the scenario's.
void FillFromIterate(const transcription::SolverFrame& frame,
                     const transcription::CollocationProblem& problem, NlpIterate iterate,
                     Solution* solution) {
  if (iterate.x.size() != static_cast<size_t>(problem.num_variables())) return;
  const double* x = iterate.x.data();
  solution->final_time = problem.FinalTime(x);
  solution->energy_trolley = problem.FinalEnergy(x, model::kTrolleyDrive);
  solution->energy_hoist = problem.FinalEnergy(x, model::kHoistDrive);
  solution->energy_auxiliary = problem.scenario().drives.auxiliary_power * solution->final_time;
  solution->losses = transcription::LossesOf(problem, x);
  solution->power_peaks = transcription::PeaksOf(problem, x);
  solution->storage = transcription::StorageOf(problem, x);
  solution->trajectory = frame.Trajectory(problem, x);
  solution->intervals_at_resolution_bound = transcription::IntervalsAtDurationBound(problem, x);
  solution->resolution_bound = problem.scenario().discretization.max_interval_periods.value_or(0.0);
  solution->resolution_bound_automatic =
      transcription::HasAutomaticResolutionBound(frame.scenario());
  solution->iterate = std::move(iterate);
}

// The transcription's refusal of a grid, in the user's frame; empty when there is none.
std::string GridConflict(const transcription::SolverFrame& frame,
                         const transcription::CollocationProblem& problem) {
  if (problem.grid_conflict().empty()) return "";
  std::string message = problem.grid_conflict();
  if (frame.mirrored()) message += " (positions of the loading move's mirror image, x -> -x)";
  return message;
}

}  // namespace

bool CheckSolvable(const Scenario& scenario, std::string* error) {
  if (!scenario.IsValid(error)) return false;
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  const std::string conflict = GridConflict(frame, problem);
  if (conflict.empty()) return true;
  if (error != nullptr) *error = conflict;
  return false;
}

Solution SolutionFromIterate(const Scenario& scenario, const SolveSummary& summary,
                             NlpIterate iterate) {
  Solution solution;
  solution.scenario = scenario;
  solution.summary = summary;
  std::string error;
  if (!scenario.IsValid(&error)) return solution;
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  FillFromIterate(frame, problem, std::move(iterate), &solution);
  return solution;
}

Solution Solve(const Scenario& scenario, const SolveOptions& options,
               const NlpIterate* warm_start) {
  const auto start = std::chrono::steady_clock::now();
  Solution solution;
  solution.scenario = scenario;
  SolveSummary& summary = solution.summary;
  summary.backend = options.backend;
  std::string error;
  // The memory estimate before the transcription: a discretization too large for the machine
  // is refused in milliseconds instead of swapping for hours.
  if (!scenario.IsValid(&error) || !options.IsValid(&error) ||
      !CheckMemoryEstimate(scenario, options.memory_limit, &error)) {
    summary.status = SolveStatus::kInvalidInput;
    summary.solver_status = "Invalid_Input";
    summary.message = error;
    return solution;
  }
  const std::unique_ptr<solver::NlpSolver> optimizer =
      solver::MakeNlpSolver(options.backend, options.ipopt_options, &error);
  if (optimizer == nullptr) {
    summary.status = SolveStatus::kInvalidInput;
    summary.solver_status = "Invalid_Option";
    summary.message = error;
    return solution;
  }

  // A point payload moving in +x (solver_frame.h); warm starts are in that frame too.
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  if (const std::string conflict = GridConflict(frame, problem); !conflict.empty()) {
    summary.status = SolveStatus::kInvalidInput;
    summary.solver_status = "Invalid_Input";
    summary.message = conflict;
    return solution;
  }
  summary.num_variables = problem.num_variables();
  summary.num_constraints = problem.num_constraints();
  summary.jacobian_nonzeros = problem.JacobianPattern().size();
  summary.hessian_nonzeros = problem.HessianPattern().size();

  nlp::SolverSettings settings;
  settings.max_iterations = options.max_iterations;
  settings.tolerance = options.tolerance;
  settings.complementarity_tolerance = options.complementarity_tolerance;
  settings.print_level = options.print_level;
  // A cold start of a slow move (the automatic resolution bound: energy outweighs time) keeps
  // IPOPT's adaptive barrier rule from falling back to its monotone mode, as a warm start
  // does (ipopt_solver.cpp). There the fallback drove mu to 1e-10 with the dual infeasibility
  // still ~1, then back up to 1e-5: tests/data/real40t-unit.json (N 30, d 2) took 496 / 204 /
  // 233 / 315 iterations at alpha 0.1 / 0.5 / 0.9 / 0.99, 200 / 213 / 296 / 253 without it, all
  // verified. Not for other moves: the presets at alpha 0.1 / 0.5 / 0.9 would go from 192 / 173
  // / 186 (post-panamax) and 152 / 203 / 189 (megamax) to 184 / 150 / 145 and 154 / 245 / 250.
  settings.never_monotone_barrier =
      warm_start == nullptr && transcription::HasAutomaticResolutionBound(frame.scenario());
  if (options.progress) {
    // The optimizer sees the scaled objective; people read the scenario's J (as in the summary).
    const double objective_scale = problem.scaling().objective;
    settings.progress = [&options, objective_scale](SolveProgress p) {
      p.objective *= objective_scale;
      options.progress(p);
    };
  }
  if (options.time_limit > 0) {
    settings.time_limit = options.time_limit;
    settings.deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(options.time_limit));
  }
  // The solver sees the scenario in its characteristic units; everything it hands back is
  // turned into SI here, so nothing after this point knows the scaling.
  const nlp::ScaledProblem scaled(problem, problem.scaling());
  NlpIterate scaled_warm_start;
  if (warm_start != nullptr) scaled_warm_start = scaled.ToScaled(*warm_start);
  const NlpIterate* start_from = warm_start != nullptr ? &scaled_warm_start : nullptr;
  nlp::SolverResult result = optimizer->Solve(scaled, settings, start_from);
  result.solution = scaled.FromScaled(result.solution);

  summary.status = result.status;
  summary.solver_status = result.status_name;
  summary.message = result.message;
  // A failure says what it most likely ran into and what to try (issue 11).
  const std::string advice = FailureAdvice(scenario, result.status, warm_start != nullptr);
  if (!advice.empty()) summary.message += (summary.message.empty() ? "" : "; ") + advice;
  summary.iterations = result.iterations;
  summary.objective = result.solution.x.size() == static_cast<size_t>(problem.num_variables())
                          ? problem.Objective(result.solution.x.data())
                          : result.objective * problem.scaling().objective;
  summary.evaluation_time = result.evaluation_time;
  summary.solver_time = result.total_time - result.evaluation_time;
  summary.kkt_time = result.kkt_time;
  FillFromIterate(frame, problem, std::move(result.solution), &solution);
  summary.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

}  // namespace stsopt
