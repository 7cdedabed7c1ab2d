// Solving one crane transfer: options, the summary of the run, the trajectory found.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "stsopt/scenario.h"

namespace stsopt {

// The NLP solver and its KKT (linear system) solve.
// kIpoptMumps: IPOPT with MUMPS, the reference.
// kIpoptLdl: IPOPT with our sparse LDL^T (AMD order, exact inertia by Sylvester's law, zero
// pivots reported as singular so IPOPT regularizes, iterative refinement), behind IPOPT's MA27
// interface (src/linear_solver/).
// kIpoptStage (experimental): the same, but IPOPT's main system is factored in the NLP's stage
// order (linear_solver/stage_ldlt.h: each stage condensed to its border with sparse threshold
// pivots, Bunch-Kaufman on the rest). IPOPT's restoration phase hands the linear solver a
// system of the main one's size and layout, so StageLdlt factors it too; only a problem without
// stages goes the kIpoptLdl way.
// kStageIpm (experimental prototype): not IPOPT but our own primal-dual interior point method
// (src/ip_algorithm/: IPOPT's filter line search in simplified form, no restoration phase)
// over the same stage-ordered factorization; it takes no ipopt_options.
enum class Backend { kIpoptMumps, kIpoptLdl, kIpoptStage, kStageIpm };
const char* ToString(Backend backend);  // "ipopt-mumps", "ipopt-ldl", "ipopt-stage", "stage-ipm"
const std::vector<Backend>& AllBackends();
bool BackendFromString(const std::string& name, Backend* backend);
// The optimizer behind a backend, as a status line names it: "IPOPT", or "stage-ipm".
const char* OptimizerName(Backend backend);

// One iterate of the optimizer (0: its start), for a progress display (IPOPT's intermediate
// callback, or stage-ipm's own at the same points).
struct SolveProgress {
  int iteration = 0;
  double objective = 0.0;       // the scenario's objective J at this iterate, as in the summary
  double infeasibility = 0.0;   // IPOPT's inf_pr, the largest scaled constraint violation
  double regularization = 0.0;  // IPOPT's rg: the Hessian regularization delta_w, 0 when none
  double elapsed = 0.0;         // [s] since this IPOPT run began
};

struct SolveOptions {
  Backend backend = Backend::kIpoptMumps;
  int max_iterations = 3000;
  double tolerance = 1e-8;       // IPOPT `tol`
  // IPOPT `compl_inf_tol`, in the NLP's characteristic units (nlp::ScaledProblem), so the
  // same for every crane. IPOPT's own 1e-4 lets `tol` be met through the scaling by the large
  // multipliers here while the objective is still ~3e-6 (relative) above the optimum; 1e-10
  // makes neighbouring solves comparable to 1e-7 (1e-9 left the paper at alpha 0.45 1.4e-7 high).
  double complementarity_tolerance = 1e-10;
  int print_level = 0;           // IPOPT `print_level` (0 = silent, 5 = IPOPT's default)
  // Expert settings passed to IPOPT verbatim, after ours (so they win): name -> value.
  // Each value is parsed as the type IPOPT registered for that option (integer, number or
  // text), whatever its spelling: "1" sets a number option to 1.0; an unknown name or a value
  // that does not parse whole as the option's type is refused.
  std::map<std::string, std::string> ipopt_options;
  // Called after every IPOPT iteration when set (in the solving process only).
  std::function<void(const SolveProgress&)> progress;
  // Wall-clock budget of one Solve in s, set-up and a cold retry included; 0: none. A solve
  // still running then stops after the iteration under way, with status kTimeLimit.
  double time_limit = 0.0;
  // [bytes] Solve refuses (kInvalidInput, naming discretization.intervals) a scenario whose
  // estimated memory (problem_size_estimate.h) exceeds this or the machine's available memory,
  // whichever is less; 0: the available memory alone.
  double memory_limit = 0.0;

  bool IsValid(std::string* error) const;
};

// kConverged: IPOPT met `tol` and `compl_inf_tol` (SolveOptions), the only status that counts
// as a solution.
// kAcceptable: IPOPT stopped at its acceptable level (Solved_To_Acceptable_Level), tolerances
// about 100x looser than ours: not a solution (not written, not on the front, no warm start).
// kTimeLimit: stopped at SolveOptions::time_limit; not a solution.
// kInvalidInput: the scenario or the options were refused before any solving (see message).
enum class SolveStatus {
  kConverged, kAcceptable, kInfeasible, kIterationLimit, kTimeLimit, kFailed, kInvalidInput };
const char* ToString(SolveStatus status);
// Every status, in declaration order; and the inverse of ToString (false for an unknown name).
const std::vector<SolveStatus>& AllSolveStatuses();
bool SolveStatusFromString(const std::string& name, SolveStatus* status);

// What a run of the NLP solver did, in the spirit of Ceres' Solver::Summary.
struct SolveSummary {
  SolveStatus status = SolveStatus::kFailed;
  Backend backend = Backend::kIpoptMumps;  // what solved it (SolveOptions::backend)
  std::string solver_status;  // the backend's own status name, e.g. "Solve_Succeeded"
  std::string message;        // a one-line diagnosis when not converged
  int iterations = 0;
  double objective = 0.0;
  double wall_time = 0.0;        // [s] whole solve, set-up included
  double evaluation_time = 0.0;  // [s] model, constraints and their derivatives
  double solver_time = 0.0;      // [s] the rest of the NLP solver (linear algebra mostly)
  double kkt_time = 0.0;         // [s] of solver_time, the KKT solves (factor, solve, refine)
  int num_variables = 0;
  int num_constraints = 0;
  int jacobian_nonzeros = 0;
  int hessian_nonzeros = 0;

  bool converged() const { return status == SolveStatus::kConverged; }
  std::string BriefReport() const;
  std::string FullReport() const;
};

// One row per interval end and collocation point, in order of x_p.
struct TrajectoryPoint {
  double x_p = 0, t = 0, dx_p = 0, y_p = 0, dy_p = 0, l = 0, dl = 0, theta = 0, dtheta = 0;
  double E_T = 0, E_H = 0;    // epigraph energies integrated so far [J]
  double F_T = 0, F_H = 0;    // inputs of the interval the point belongs to [N]
  double P_T = 0, P_H = 0;    // drive powers [W]
  double z_T = 0, z_H = 0;    // epigraph variables (upper bounds of the consumed power) [W]
  double stack_height = 0;    // s(x_p) [m]
  double clearance = 0;       // h - s(x_p) - y_p [m]
  double trolley_speed = 0;   // dx_T/dt = dx_p - sin(theta) dl - l cos(theta) dtheta [m/s]
  // What the crane draws from the grid [W]: both drives with their losses and efficiencies,
  // and drives.auxiliary_power; max(P_T, gamma_T P_T) + max(P_H, gamma_H P_H) for the paper's.
  // With a DC-bus store (drives.storage), P_grid is the net: the drives' and auxiliaries' bus
  // demand plus P_storage, the bus power into the store (charging less discharging, constant
  // over an interval: an interval end shows the interval it starts); SOC its state of charge
  // [J]. Both 0 without a store.
  double P_grid = 0;
  double P_storage = 0, SOC = 0;
  // 0: the lift-off time phase A, 1: the spatial phase, 2: the set-down time phase C (issue 9);
  // a number so that it is a column like the others.
  double phase = 1;
  bool is_interval_end = false;
  // Interval index over all phases in time order (the last node belongs to the last interval).
  int interval = 0;
};

// The NLP's primal and dual point, so that a neighbouring problem can start from it. The three
// multiplier arrays are all given or all empty (a primal-only point).
struct NlpIterate {
  std::vector<double> x, bound_multipliers_lower, bound_multipliers_upper, constraint_multipliers;
  bool empty() const { return x.empty(); }
};

// The largest powers of a plan [W]: motoring (drawn, > 0) and regenerating (given back, as a
// negative number) per drive at the wheel and the rope, and the grid's P_grid (both drives
// with their losses, and the auxiliaries), at every point where the NLP's power rows are (each
// interval end with the inputs of both intervals it joins).
struct PowerPeaks {
  double trolley = 0, hoist = 0, grid = 0;
  double trolley_regenerating = 0, hoist_regenerating = 0, grid_regenerating = 0;
  // The largest each drive draws from the grid, its losses included (>= 0).
  double trolley_grid = 0, hoist_grid = 0;
  // The largest bus demand (both drives and the auxiliaries): what the grid would see at the
  // same trajectory without the DC-bus store; `grid` itself with no store.
  double grid_without_storage = 0;
};

// What a DC-bus store (drives.storage) did over the move [J]; all 0 without one.
struct StorageOutcome {
  double energy = 0.0;  // the net bus energy into the store: charged less discharged
  double initial_charge = 0.0, final_charge = 0.0;  // its state of charge at start and end
  // The lowest and highest state of charge at the interval ends (where it is extreme).
  double lowest_charge = 0.0, highest_charge = 0.0;
  // What its round trip lost: energy - (final_charge - initial_charge), >= 0 but for IPOPT's
  // relaxed bounds, which let an idle store's be a few nJ below 0 (README, "DC-bus storage").
  double Loss() const { return energy - (final_charge - initial_charge); }
};

// Where the grid's energy goes besides the crane's motion, integrated along the plan [J]
// (README, "Drive losses"): the drives' copper and friction losses, and what the converters'
// efficiencies lose (motoring (1 / eta_m - 1) e, regenerating (1 - eta_r) |e|).
struct EnergyLosses {
  double copper = 0.0, friction = 0.0, conversion = 0.0;
};

struct Solution {
  Scenario scenario;  // as used (with the alpha and discretization of this solve)
  SolveSummary summary;
  double final_time = 0.0;
  // What each drive draws from the grid, its losses included (the epigraph integrals E_T, E_H).
  double energy_trolley = 0.0;
  double energy_hoist = 0.0;
  double energy_auxiliary = 0.0;  // drives.auxiliary_power * final_time
  StorageOutcome storage;
  // What the grid delivers: the bus demand and what it put into the store.
  double energy_total() const { return EnergyWithoutStorage() + storage.energy; }
  // The bus demand alone: what the grid would deliver for the same trajectory with no store.
  double EnergyWithoutStorage() const {
    return energy_trolley + energy_hoist + energy_auxiliary;
  }
  EnergyLosses losses;
  PowerPeaks power_peaks;  // see PeakPowersOf
  std::vector<TrajectoryPoint> trajectory;
  NlpIterate iterate;
  // The move intervals at the resolution bound (within 1 %): where there are
  // any, the grid, not the crane, limits how slow the move is, and more intervals may find a
  // slower, cheaper one. 0 without the bound.
  int intervals_at_resolution_bound = 0;
  // [sway periods] The resolution bound the NLP had (0 for none): the scenario's
  // discretization.max_interval_periods, or, without it and without an `objective` block at
  // crane scale (energy outweighs time: ObjectiveScaleWarning), an automatic 0.25.
  double resolution_bound = 0.0;
  bool resolution_bound_automatic = false;
};


// The solution's power_peaks (computed with its trajectory from the NLP point).
PowerPeaks PeakPowersOf(const Solution& solution);

// What a solution means, for people: the objective and its two terms, the time, the energies
// and the peak powers, in s, kWh and kW at crane scale (J and W at lab scale). Several lines.
std::string ResultReport(const Solution& solution);

// Solves the spatial-coordinate time/energy problem of the paper for `scenario`.
// `warm_start`, when given and its x of the transcription's size, is the starting point: primal
// and dual when it holds all three multiplier arrays, the primal point alone (IPOPT estimates
// the multipliers) when it holds none. Some multipliers without the others, or of the wrong
// size, are refused (kInvalidInput, the array named). An x of another size starts cold.
// Invalid input is reported through summary.status = kInvalidInput and summary.message.
Solution Solve(const Scenario& scenario, const SolveOptions& options,
               const NlpIterate* warm_start = nullptr);

// What Solve() refuses before solving (kInvalidInput) that the scenario alone decides:
// Scenario::IsValid and the transcription's own checks (a grid that cannot keep a rest
// point's window or the container's footprint clear). For a check of many scenarios before any
// solve; names the field on failure.
bool CheckSolvable(const Scenario& scenario, std::string* error);

// The solution at the NLP point `iterate` of `scenario`'s transcription: final time, energies
// and trajectory, as Solve() reports them. `iterate.x` must have the transcription's size
// (else the solution has no trajectory). For results that crossed a process or a file.
Solution SolutionFromIterate(const Scenario& scenario, const SolveSummary& summary,
                             NlpIterate iterate);

}  // namespace stsopt
