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
