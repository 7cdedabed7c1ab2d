#include "transcription/epigraph_rows.h"

#include <limits>

#include "model/drive_losses.h"
#include "transcription/drive_limit_rows.h"
#include "transcription/model_functions.h"

namespace stsopt::transcription {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;

namespace {

// Lossless drives keep the paper's PowersFunction (exact hand-written Hessian, e = P).
std::unique_ptr<PointFunction> PowersOf(const Scenario& scenario) {
  if (model::LosslessDrives(scenario.drives)) return MakePointFunction(PowersFunction{});
  return MakePointFunction(DrivePowersFunction{scenario.crane, scenario.drives});
}

}  // namespace

EpigraphRows::EpigraphRows(const Scenario& scenario, const PhaseStages& stages,
                           const CharacteristicScales& units)
    : PhaseRowFamily(scenario, stages, units), powers_(PowersOf(scenario)) {}

void EpigraphRows::AddRows(int interval, double tau, TermAssembly* rows) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Term powers;
  powers.function = powers_.get();
  for (int i = 0; i < kNumSpatialStates; ++i)
    powers.inputs.push_back(stages_.StateCombination(interval, tau, i));
  for (int i = 0; i < kNumInputs; ++i) powers.inputs.push_back(stages_.InputCombination(interval, i));
  // The outputs: P_T, P_H, and with losses e_T, e_H after them (DrivePowersFunction).
  const int electrical = powers_->num_outputs() == kNumDrives ? 0 : kNumDrives;
  powers.rows.resize(powers_->num_outputs());
  Limits limits = scenario_.limits;
  for (int d = 0; d < kNumDrives; ++d) {
    // A held trolley's z_T is fixed at 0 (SetTimeNodeBounds): its rows would be 0 >= 0.
    if (d == model::kTrolleyDrive && stages_.TrolleyHeld()) {
      limits.trolley_power.reset();
      continue;
    }
    // z >= e / eta_m and z >= eta_r e: their max is the grid power, as 1 / eta_m >= eta_r.
    const double motoring = model::MotoringEfficiency(scenario_, d);
    const double regenerating = model::RegenerationEfficiency(scenario_, d);
    const LinearCombination z = stages_.AuxCombination(interval, tau, d);
    const int consumed = rows->AddRow(0.0, kInf, units_.Power(d));
    rows->AddLinear(consumed, z, 1.0);
    powers.rows[electrical + d].emplace_back(consumed, -1.0 / motoring);
    if (motoring != 1.0 || regenerating != 1.0) {  // both 1: the two rows are the same row
      const int regenerated = rows->AddRow(0.0, kInf, units_.Power(d));
      rows->AddLinear(regenerated, z, 1.0);
      if (regenerating != 0.0) powers.rows[electrical + d].emplace_back(regenerated, -regenerating);
    }
  }
  AddPowerLimitRows(limits, units_, &powers, rows);
  rows->AddTerm(std::move(powers));
}

}  // namespace stsopt::transcription
