#include "transcription/drive_limit_rows.h"

#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "transcription/model_functions.h"

namespace stsopt::transcription {

using model::kNumDrives;

void AddPowerLimitRows(const Limits& limits, const CharacteristicScales& units, Term* powers,
                       TermAssembly* rows) {
  const std::optional<double> power_limits[kNumDrives] = {limits.trolley_power,
                                                          limits.hoist_power};
  for (int d = 0; d < kNumDrives; ++d) {
    if (!power_limits[d]) continue;
    powers->rows[d].emplace_back(rows->AddRow(-*power_limits[d], *power_limits[d], units.Power(d)),
                                 1.0);
  }
}

void GridPowerRows::AddRows(int interval, double tau, TermAssembly* rows) {
  // A z of degree q <= 1 is largest at an end of the interval, so the rows there hold it at
  // every point in between (and a row at a collocation point would repeat them, a linearly
  // dependent active set); higher degrees get a row at each epigraph point.
  std::vector<LinearCombination> ceilings;
  for (const MovePiece* piece : pieces_)
    if (LinearCombination ceiling = piece->GridPowerCeiling(); !ceiling.empty())
      ceilings.push_back(std::move(ceiling));
  if (!scenario_.limits.grid_power && ceilings.empty()) return;
  const int aux_degree = scenario_.discretization.aux_degree;
  if (aux_degree == 0 && tau != 0.0) return;
  if (aux_degree == 1 && tau != 0.0 && tau != 1.0) return;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double auxiliary = scenario_.drives.auxiliary_power;
  const LinearCombination grid = GridPower(interval, tau);
  if (scenario_.limits.grid_power) {
    const int row = rows->AddRow(-kInf, *scenario_.limits.grid_power - auxiliary,
                                 units_.GridPower());
    rows->AddLinear(row, grid, 1.0);
  }
  for (const LinearCombination& ceiling : ceilings) {  // ceiling - grid >= auxiliary
    const int row = rows->AddRow(auxiliary, kInf, units_.GridPower());
    rows->AddLinear(row, ceiling, 1.0);
    rows->AddLinear(row, grid, -1.0);
  }
}

LinearCombination GridPowerRows::GridPower(int interval, double tau) const {
  LinearCombination grid;
  for (int d = 0; d < kNumDrives; ++d) {
    const LinearCombination z = stages_.AuxCombination(interval, tau, d);
    grid.insert(grid.end(), z.begin(), z.end());
  }
  for (const MovePiece* piece : pieces_) {
    const LinearCombination term = piece->GridPowerTerm(first_interval_ + interval, tau);
    grid.insert(grid.end(), term.begin(), term.end());
  }
  return grid;
}

TrolleySpeedRows::TrolleySpeedRows(const Scenario& scenario, const PhaseStages& stages,
                                   const CharacteristicScales& units)
    : PhaseRowFamily(scenario, stages, units), trolley_speed_(MakePointFunction(TrolleySpeedFunction{})) {}

void TrolleySpeedRows::AddRows(int interval, double tau, TermAssembly* rows) {
  // The speed depends on the state alone, so an interval's end is the next one's start (one
  // row, not two; a phase's end node is the next phase's start, joined by continuity), and the
  // rest points, where every state entering it is fixed at rest, need none.
  if (!scenario_.limits.trolley_speed || tau == 1.0 || stages_.AtRest(interval, tau) ||
      stages_.TrolleyHeld())
    return;
  const double limit = *scenario_.limits.trolley_speed;
  Term speed;
  speed.function = trolley_speed_.get();
  for (int component : TrolleySpeedFunction::kStates)
    speed.inputs.push_back(stages_.StateCombination(interval, tau, component));
  speed.rows = {{{rows->AddRow(-limit, limit, units_.speed()), 1.0}}};
  rows->AddTerm(std::move(speed));
}

}  // namespace stsopt::transcription
