#include "transcription/storage_outcome.h"

#include <algorithm>

namespace stsopt::transcription {

double StoragePowerOf(const CollocationProblem& problem, const double* x, int move_interval) {
  const StorageLayout* layout = problem.storage();
  if (layout == nullptr) return 0.0;
  return x[layout->charge(move_interval)] - x[layout->discharge(move_interval)];
}

double ChargeStateAt(const CollocationProblem& problem, const double* x, int move_interval,
                     double tau) {
  const StorageLayout* layout = problem.storage();
  if (layout == nullptr) return 0.0;
  const double start = x[layout->charge_state(move_interval)];
  const double end = x[layout->charge_state(move_interval + 1)];
  if (tau == 0.0) return start;
  if (tau == 1.0) return end;
  double s0[kNumTimePhaseStates], s[kNumTimePhaseStates], s1[kNumTimePhaseStates];
  problem.MoveStateAt(x, move_interval, 0.0, s0);
  problem.MoveStateAt(x, move_interval, tau, s);
  problem.MoveStateAt(x, move_interval, 1.0, s1);
  const double elapsed = s1[model::kTime] - s0[model::kTime];
  if (!(elapsed > 0.0)) return start;
  return start + (end - start) * (s[model::kTime] - s0[model::kTime]) / elapsed;
}

StorageOutcome StorageOf(const CollocationProblem& problem, const double* x) {
  StorageOutcome outcome;
  const StorageLayout* layout = problem.storage();
  if (layout == nullptr) return outcome;
  const int last = layout->intervals();
  // q_K as the NLP has it: an idle store's is a few nJ off 0, IPOPT's bound relaxation
  // (README, "DC-bus storage"), and the energy total counts it like the drives' energies.
  outcome.energy = x[layout->bus_energy(last)];
  outcome.initial_charge = x[layout->charge_state(0)];
  outcome.final_charge = x[layout->charge_state(last)];
  outcome.lowest_charge = outcome.highest_charge = outcome.initial_charge;
  for (int j = 1; j <= last; ++j) {
    outcome.lowest_charge = std::min(outcome.lowest_charge, x[layout->charge_state(j)]);
    outcome.highest_charge = std::max(outcome.highest_charge, x[layout->charge_state(j)]);
  }
  return outcome;
}

}  // namespace stsopt::transcription
