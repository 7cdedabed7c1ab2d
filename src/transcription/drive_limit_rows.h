// The drive limits of the scenario (limits.trolley_power, hoist_power, grid_power,
// trolley_speed) as rows at the points of an interval. The force limits and limits.hoist_speed
// are bounds on variables (state_bounds.h).
#pragma once

#include <memory>

#include "transcription/point_function.h"
#include "transcription/phase_stages.h"
#include "transcription/storage_rows.h"

namespace stsopt::transcription {

// -P_max <= P <= P_max for each drive with a power limit, as further rows of `powers`, the term
// whose outputs are P_T and P_H (epigraph_rows.h): one evaluation serves both.
void AddPowerLimitRows(const Limits& limits, const CharacteristicScales& units, Term* powers,
                       TermAssembly* rows);

// The grid power z_T + z_H + drives.auxiliary_power, linear in z, plus the store's net power
// c - d when there is a store (`storage`, whose move interval `first_interval` is the phase's
// interval 0): <= limits.grid_power, and <= the peak variable p (objective.peak_weight;
// peak_variable < 0 when there is none).
class GridPowerRows final : public PhaseRowFamily {
 public:
  GridPowerRows(const Scenario& scenario, const PhaseStages& stages,
                const CharacteristicScales& units, int peak_variable,
                const StorageLayout* storage = nullptr, int first_interval = 0)
      : PhaseRowFamily(scenario, stages, units),
        peak_variable_(peak_variable),
        storage_(storage),
        first_interval_(first_interval) {}
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  // z_T + z_H (+ c - d) at the point.
  LinearCombination GridPower(int interval, double tau) const;
  int peak_variable_;
  const StorageLayout* storage_;
  int first_interval_;
};

// -v_max <= dx_T/dt <= v_max for limits.trolley_speed.
class TrolleySpeedRows final : public PhaseRowFamily {
 public:
  TrolleySpeedRows(const Scenario& scenario, const PhaseStages& stages,
                   const CharacteristicScales& units);
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  std::unique_ptr<PointFunction> trolley_speed_;
};

}  // namespace stsopt::transcription
