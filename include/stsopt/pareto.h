// The time/energy trade-off: solving for many alphas and reading the Pareto front off them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {

// 0.01, 0.02, ..., 0.99: the paper's sweep.
std::vector<double> DefaultParetoAlphas();

// How one alpha of a sweep was started.
enum class StartKind {
  kCold,             // from the built-in initial guess
  kWarm,             // from the converged neighbour's primal and dual point
  kColdAfterWarm,    // the warm start failed, this is the cold retry
};
const char* ToString(StartKind start);

// One alpha of the sweep.
struct ParetoPoint {
  double alpha = 0.0;
  SolveStatus status = SolveStatus::kFailed;
  std::string solver_status;  // IPOPT's status name
  std::string message;        // diagnosis when not converged
  double objective = 0.0;
  double final_time = 0.0;       // [s]
  double energy_trolley = 0.0;   // [J]
  double energy_hoist = 0.0;     // [J]
  double energy_auxiliary = 0.0; // [J] drives.auxiliary_power * final_time
  double energy_storage = 0.0;   // [J] net bus energy into the DC-bus store (Solution::storage)
  int iterations = 0;            // of the solve that produced the result (the retry's, if any)
  int warm_iterations = 0;       // spent in a failed warm attempt before the cold retry
  double wall_time = 0.0;        // [s] all attempts
  StartKind start = StartKind::kCold;
  double warm_start_alpha = 0.0;  // the neighbour it started from, when warm
  // Another converged point has both less time and less energy (a local minimum): shown, but
  // not part of the front.
  bool dominated = false;

  bool converged() const { return status == SolveStatus::kConverged; }
  // What the grid delivers, as Solution::energy_total().
  double energy_total() const {
    return energy_trolley + energy_hoist + energy_auxiliary + energy_storage;
  }
};

// "alpha = 0.5 uses 25.6 % less energy than alpha = 0.99 and takes 3.4 % longer".
// Energies may be negative (a lowering transfer regenerates more than it uses), so percentages
// are of |E_ref|, and a positive saving always means less energy.
struct Tradeoff {
  double alpha = 0.0;            // the cheaper, slower solution
  double reference_alpha = 0.0;  // the faster one it is compared with
  double energy_saving = 0.0;          // [J] E_ref - E
  double energy_saving_percent = 0.0;  // 100 (E_ref - E) / |E_ref| (not finite when E_ref = 0)
  double time_increase_percent = 0.0;  // 100 (t - t_ref) / t_ref
  std::string Sentence() const;
};

// The alphas highlighted when none are named: the smallest, the middle and the largest of
// `alphas` (the lower middle of an even count), ascending, each once: 0.01, 0.5, 0.99 for the
// default sweep; both for two alphas; the one for one.
std::vector<double> DefaultHighlights(const std::vector<double>& alphas);

// Each alpha in (0, 1], no two within 1e-9 of each other; else *error names the one at fault
// ("alphas: ...").
bool AlphasAreValid(const std::vector<double>& alphas, std::string* error);

struct ParetoOptions {
  std::vector<double> alphas = DefaultParetoAlphas();  // each in (0, 1], no repeats
  std::vector<double> highlight{0.01, 0.5, 0.99};      // each one of `alphas` (see above)
  // Worker processes solving chains side by side. Each worker is a process of its own: IPOPT
  // 3.11's MUMPS interface keeps unguarded static state (see README), so threads are unsafe.
  int jobs = 1;
  // Start each alpha from its converged neighbour (true) or every alpha cold (false).
  bool continuation = true;
  // A warm start still going after this many iterations is abandoned for a cold retry: it
  // has lost its way, and a cold solve of the paper takes 70-130.
  int warm_max_iterations = 200;
  // The sorted alphas are cut into chains of at most this many; each chain starts cold at its
  // middle alpha and continues outward in both directions. The cut depends on the alphas only,
  // never on `jobs`, so that every job count gives the same front. Without continuation every
  // alpha is its own chain: nothing passes between alphas, and every worker can take one.
  int chain_length = 25;
  SolveOptions solve;
  // Replay the highlighted solutions in the time domain (Verify), as `stsopt solve` does.
  bool verify = true;
  // Called in the calling process after each alpha, with the number done so far.
  std::function<void(const ParetoPoint& point, int done, int total)> progress;

  bool IsValid(std::string* error) const;

  // How the sweep will run, for progress estimates: its continuation chains, the alphas it
  // starts cold (one per chain, or every alpha without continuation) and the workers busy
  // (no more than there are chains; each runs whole chains).
  int PlannedChains() const;
  int PlannedChainLength() const;  // chain_length, or 1 without continuation
  int PlannedColdStarts() const;
  int PlannedWorkers() const;
};

struct ParetoFront {
  Scenario scenario;                  // alpha aside, as solved
  std::vector<ParetoPoint> points;    // ascending alpha
  std::vector<Solution> highlighted;  // in the order of ParetoOptions::highlight
  // Verify() of each converged highlighted solution, same order; empty when not verified.
  std::vector<Verification> verifications;
  std::vector<Replay> drive_replays;  // the drive replay of each verification, for the figures
  std::vector<Tradeoff> tradeoffs;    // every pair of converged highlighted solutions
  int jobs = 1;
  int chains = 0;
  double wall_time = 0.0;  // [s] the whole sweep

  int converged_count() const;
  // The converged point with the smallest / largest alpha; nullptr when none converged.
  const ParetoPoint* slowest() const;
  const ParetoPoint* fastest() const;
  // The highlighted solution's verification, nullptr when it was not verified.
  const Verification* verification_of(size_t highlighted_index) const;
  // The highlighted solution at `alpha` was replayed and is NOT verified: its numbers are the
  // plan's, which the crane does not carry out as planned. False when not highlighted or not
  // replayed (--no-verify).
  bool not_verified_at(double alpha) const;
  // The highlighted solutions that were replayed and are NOT verified, the one whose drive
  // replay goes deepest into a stack last (the next step should cover it, and so the others).
  std::vector<size_t> NotVerifiedDeepestLast() const;
  // " (alpha 0.50 NOT verified)" for a trade-off involving such solutions, else "".
  std::string NotVerifiedNote(const Tradeoff& tradeoff) const;
  std::string Report() const;  // a few lines for people
};

// Solves `scenario` for every alpha in options.alphas. Invalid options give an empty front
// and *error (when given) says why; a failed alpha is a point with its status, never dropped.
ParetoFront SweepParetoFront(const Scenario& scenario, const ParetoOptions& options,
                             std::string* error = nullptr);

// Marks dominated points: another converged point is faster and cheaper by more than the
// solver's accuracy (1e-6 of the larger magnitude, whatever the sign of the energies), so that
// ties along a kink of the front are not flagged.
void MarkDominated(std::vector<ParetoPoint>* points);

// For each pair of converged highlighted points (slower one first).
std::vector<Tradeoff> ComputeTradeoffs(const std::vector<ParetoPoint>& points,
                                       const std::vector<double>& highlight);

// "0.50": two decimals, more when the alpha needs them (0.505 -> "0.505").
std::string AlphaLabel(double alpha);

}  // namespace stsopt
