#include "transcription/storage_rows.h"

#include <cmath>
#include <limits>

namespace stsopt::transcription {
namespace {

// [c, d, t_0, t_1] -> [c (t_1 - t_0), d (t_1 - t_0)]: the energies charged and discharged.
struct StorageStepFunction {
  static constexpr int kInputs = 4;
  static constexpr int kOutputs = 2;
  template <class T>
  void operator()(const T* in, T* out) const {
    const T elapsed = in[3] - in[2];
    out[0] = in[0] * elapsed;
    out[1] = in[1] * elapsed;
  }
};

}  // namespace

double OneWayEfficiency(const DcBusStorage& storage) { return std::sqrt(storage.efficiency); }

void SetStorageBounds(const DcBusStorage& storage, const StorageLayout& layout,
                      std::vector<double>* lower, std::vector<double>* upper) {
  for (int k = 0; k < layout.intervals(); ++k) {
    for (int variable : {layout.charge(k), layout.discharge(k)})
      (*lower)[variable] = 0.0, (*upper)[variable] = storage.power;
  }
  for (int j = 0; j <= layout.intervals(); ++j)
    (*lower)[layout.charge_state(j)] = 0.0, (*upper)[layout.charge_state(j)] = storage.capacity;
  (*lower)[layout.charge_state(0)] = (*upper)[layout.charge_state(0)] = storage.initial_charge;
  (*lower)[layout.charge_state(layout.intervals())] = storage.RequiredFinalCharge();
  (*lower)[layout.bus_energy(0)] = (*upper)[layout.bus_energy(0)] = 0.0;
}

void SetStorageGuess(const DcBusStorage& storage, const StorageLayout& layout,
                     std::vector<double>* x) {
  for (int k = 0; k < layout.intervals(); ++k)
    (*x)[layout.charge(k)] = (*x)[layout.discharge(k)] = 0.0;
  for (int j = 0; j <= layout.intervals(); ++j) {
    (*x)[layout.charge_state(j)] = storage.initial_charge;
    (*x)[layout.bus_energy(j)] = 0.0;
  }
}

void SetStorageScales(const StorageLayout& layout, const CharacteristicScales& units,
                      std::vector<double>* scales) {
  for (int k = 0; k < layout.intervals(); ++k)
    (*scales)[layout.charge(k)] = (*scales)[layout.discharge(k)] = units.GridPower();
  for (int j = 0; j <= layout.intervals(); ++j)
    (*scales)[layout.charge_state(j)] = (*scales)[layout.bus_energy(j)] = units.energy;
}

StorageRows::StorageRows(const Scenario& scenario, const PhaseStages& stages,
                         const CharacteristicScales& units, const StorageLayout& layout,
                         int first_interval)
    : PhaseRowFamily(scenario, stages, units),
      layout_(layout),
      first_interval_(first_interval),
      eta_(OneWayEfficiency(*scenario.drives.storage)),
      step_(MakePointFunction(StorageStepFunction{})) {}

void StorageRows::AddRows(int interval, double tau, TermAssembly* rows) {
  if (tau != 0.0) return;  // one pair per interval
  const int k = first_interval_ + interval;
  // s_{k+1} - s_k - eta c dt + d dt / eta = 0 and q_{k+1} - q_k - c dt + d dt = 0.
  const int charge_row = rows->AddRow(0.0, 0.0, units_.energy);
  rows->AddLinear(charge_row, {{layout_.charge_state(k + 1), 1.0}, {layout_.charge_state(k), -1.0}},
                  1.0);
  const int bus_row = rows->AddRow(0.0, 0.0, units_.energy);
  rows->AddLinear(bus_row, {{layout_.bus_energy(k + 1), 1.0}, {layout_.bus_energy(k), -1.0}}, 1.0);
  Term step;
  step.function = step_.get();
  step.inputs = {{{layout_.charge(k), 1.0}},
                 {{layout_.discharge(k), 1.0}},
                 stages_.StateCombination(interval, 0.0, model::kTime),
                 stages_.StateCombination(interval, 1.0, model::kTime)};
  step.rows = {{{charge_row, -eta_}, {bus_row, -1.0}}, {{charge_row, 1.0 / eta_}, {bus_row, 1.0}}};
  rows->AddTerm(std::move(step));
}

}  // namespace stsopt::transcription
