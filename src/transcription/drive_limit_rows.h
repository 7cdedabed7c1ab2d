// The drive limits of the scenario (limits.trolley_power, hoist_power, grid_power,
// trolley_speed) as rows at the points of an interval. The force limits and limits.hoist_speed
// are bounds on variables (state_bounds.h).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "transcription/move_piece.h"
#include "transcription/phase_stages.h"
#include "transcription/point_function.h"

namespace stsopt::transcription {

// -P_max <= P <= P_max for each drive with a power limit, as further rows of `powers`, the term
// whose outputs are P_T and P_H (epigraph_rows.h): one evaluation serves both.
void AddPowerLimitRows(const Limits& limits, const CharacteristicScales& units, Term* powers,
                       TermAssembly* rows);

// The grid power z_T + z_H + drives.auxiliary_power, linear in z, plus the move pieces' terms
// (move_piece.h; the phase's interval 0 is the move's interval `first_interval`):
// <= limits.grid_power, and <= each piece's ceiling.
class GridPowerRows final : public PhaseRowFamily {
 public:
  // The pieces must outlive this object.
  GridPowerRows(const Scenario& scenario, const PhaseStages& stages,
                const CharacteristicScales& units, std::vector<const MovePiece*> pieces,
                int first_interval)
      : PhaseRowFamily(scenario, stages, units),
        pieces_(std::move(pieces)),
        first_interval_(first_interval) {}
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  // z_T + z_H and the pieces' terms at the point.
  LinearCombination GridPower(int interval, double tau) const;
  std::vector<const MovePiece*> pieces_;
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
