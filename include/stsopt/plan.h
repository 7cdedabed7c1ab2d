// Planning a whole bay (issue 13; README, "Bay plans"): every leg of PlanLegs solved with
// Solve() and verified like `stsopt solve`, at each alpha, and the bay's totals.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stsopt/bay.h"
#include "stsopt/solve.h"

namespace stsopt {

// One leg solved at one alpha.
struct LegResult {
  int move = 0;  // 0-based, as BayLeg::move; files and reports count from 1
  LegKind kind = LegKind::kLaden;
  std::string box;            // BayLeg::box
  double payload_mass = 0.0;  // [kg]
  std::string from, to;       // PlaceName
  double alpha = 0.0;
  SolveStatus status = SolveStatus::kFailed;
  std::string solver_status;
  std::string message;      // the solver's diagnosis when not converged
  bool verified = false;    // converged and the drive replay bears it out
  std::string not_verified; // Verification::reason when converged and not verified
  double time = 0.0;        // [s] final_time
  double energy = 0.0;      // [J] what the grid delivers (Solution::energy_total)
  double peak_power = 0.0;  // [W] the largest grid power (PowerPeaks::grid)
  int iterations = 0;
  double wall_time = 0.0;   // [s] the solve, not the verification
  // [m] the payload's planned path, (x_p, height above the ground) at every trajectory point,
  // when converged: what the bay's profile figure draws.
  std::vector<std::array<double, 2>> path;
  bool converged() const { return status == SolveStatus::kConverged; }
};

// The bay at one alpha: the sums over its legs (only meaningful when every leg converged).
struct PlanTotals {
  double alpha = 0.0;
  int legs = 0, converged = 0, verified = 0;
  double time = 0.0;        // [s] the bay's legs one after the other
  double energy = 0.0;      // [J]
  double peak_power = 0.0;  // [W] the largest of the legs'
  double moves_per_hour = 0.0;    // moves / (time / 3600 s)
  double energy_per_move = 0.0;   // [J]
  bool complete() const { return converged == legs; }
};

class LegJournal;  // stsopt/leg_journal.h

// `--shard I/N`: solve only part I of N of the plan's legs (README, "Shards"; the rule is
// src/bay/shard.h's: move m at alpha a goes to shard (a * moves + m) mod N). 0/1 is the whole.
struct PlanShard {
  int index = 0, count = 1;
  bool whole() const { return count == 1; }
  bool IsValid(std::string* error) const;
};
// Reads "I/N"; an error names --shard and the reason.
bool ParsePlanShard(const std::string& text, PlanShard* shard, std::string* error);

struct PlanOptions {
  std::vector<double> alphas;  // each in (0, 1]; empty: the bay's own alpha
  int jobs = 1;                // worker processes; 1 solves in this process
  SolveOptions solve;
  bool verify = true;          // replay every converged leg (Verify)
  // [moves/h] > 0: find the cheapest plan (least total energy) whose moves per hour reach it.
  // With the scales fixed, minimising the bay's energy subject to its total time gives every leg
  // the same multiplier, so every leg shares one alpha and the search is over alpha alone
  // (README, "The rate target"): the alphas solved, refined by bisection between the two
  // adjacent ones that bracket the target.
  std::optional<double> target_moves_per_hour;
  int target_bisections = 3;   // at most this many extra alphas, each every leg; 0..10
  // Only this part of the legs; not with target_moves_per_hour, whose bisection needs every
  // leg at each alpha it tries.
  PlanShard shard;
  // When set (not owned): every leg whose LegKey it holds is taken from it, not solved, and every
  // other finished leg is appended to it at once (stsopt/leg_journal.h).
  LegJournal* journal = nullptr;
  // After every finished leg, in this process: the result, how many are done of how many.
  std::function<void(const LegResult& leg, int done, int total)> progress;
  bool IsValid(std::string* error) const;
};

// The outcome of PlanOptions::target_moves_per_hour.
struct TargetChoice {
  double target = 0.0;  // [moves/h]
  bool met = false;     // some alpha with every leg converged reaches the target
  // When met: the chosen alpha (least bay energy among those reaching the target) and its totals.
  double alpha = 0.0;
  double moves_per_hour = 0.0;
  double energy_per_move = 0.0;  // [J]
  std::vector<double> bisected;  // the alphas the search added to PlanOptions::alphas, in order
};

struct BayPlan {
  std::string bay;  // Bay::name
  int moves = 0;
  int legs_per_alpha = 0;
  std::vector<double> alphas;     // ascending, as solved
  std::vector<LegResult> legs;    // for each alpha (in that order) every leg in order
  std::vector<PlanTotals> totals; // one per alpha; none for a shard
  // A shard's part (PlanOptions::shard): legs holds only its legs, tasks[i] is legs[i]'s index in
  // the whole plan's order (alpha index * legs_per_alpha + leg).
  PlanShard shard;
  std::vector<int> tasks;
  // SHA-256 over every task's LegKey in the whole plan's order (all shards'): two runs with the
  // same key solve the same problems with the same options.
  std::string plan_key;
  int solved = 0, from_journal = 0;  // of legs: solved in this run, taken from the journal
  std::string journal_error;          // the journal could not be written: the run stopped
  int jobs = 1;            // worker processes used: PlanOptions::jobs, at most one per leg
  int jobs_asked = 1;      // PlanOptions::jobs
  bool verify = true;      // PlanOptions::verify: false, and no leg is verified
  double wall_time = 0.0;  // [s] the whole plan
  std::optional<TargetChoice> target;  // PlanOptions::target_moves_per_hour
  int converged_count() const;
  int verified_count() const;
};

// Plans the bay: PlanLegs, then every leg at every alpha, each a cold Solve() in a worker
// process of its own (util/worker_processes.h) when options.jobs > 1, verified when
// options.verify. A refused bay or options: legs empty, *error says why.
BayPlan PlanBay(const Bay& bay, const PlanOptions& options, std::string* error);

// [moves/h] as people read it: two decimals, rounded down, so that a rate just short of a target
// (128.996 against 129) never reads as meeting it (128.99). summary.md and the CLI alike.
std::string MovesPerHourText(double moves_per_hour);

// plan.csv: one row per leg and alpha: move, leg, box, mass, from, to, alpha, status,
// verified, t_s, energy_kWh, peak_kW, iterations; every number exact.
std::string PlanToCsv(const BayPlan& plan);
// plan.json: the same legs (SI: time_s, energy_J, peak_power_W), the totals per alpha and how
// the plan ran.
std::string PlanToJson(const BayPlan& plan, int indent = 2);
// summary.md: per alpha moves per hour, kWh per move, peak kW, the bay's time and energy, and
// sentences comparing the alphas.
std::string PlanSummaryMarkdown(const BayPlan& plan);
// Writes DIR/plan.csv, DIR/summary.md and DIR/plan.json (last), each atomically.
bool WritePlanResults(const std::string& directory, const BayPlan& plan, std::string* error);
// A shard's files: DIR/plan.csv (its legs only) and DIR/shard.json (last), each atomically.
bool WriteShardResults(const std::string& directory, const BayPlan& plan,
                       const std::string& bay_source, std::string* error);

// A shard's shard.json: its part, the plan key, the bay file's text (`bay_source`, for merge to
// rebuild the legs and draw the figures) and its legs' outcomes, exactly.
std::string ShardToJson(const BayPlan& plan, const std::string& bay_source);
inline constexpr const char* kShardFileName = "shard.json";

// `stsopt plan merge`: the shards in `directories` (each holding a shard.json) as the plan one
// unsharded run makes, and the bay they came from. Refuses (false, *error naming the folder and
// the reason) shards of different bays or options, a missing or repeated shard, or a shard.json
// that does not read.
bool MergePlanShards(const std::vector<std::string>& directories, Bay* bay, BayPlan* plan,
                     std::string* error);

}  // namespace stsopt
