#include "scenario/drive_checks.h"

#include <cmath>
#include <utility>
#include <vector>

#include "validation_messages.h"

namespace stsopt {
namespace {

using validation::ComputedNumber;
using validation::Fail;
using validation::Got;

bool DriveTrainIsValid(const DriveTrain& train, const std::string& path, std::string* error) {
  const std::pair<std::string, double> numbers[] = {
      {path + ".motoring_efficiency", train.motoring_efficiency},
      {path + ".copper_loss", train.copper_loss},
      {path + ".friction.coulomb", train.friction.coulomb},
      {path + ".friction.viscous", train.friction.viscous},
      {path + ".friction.smoothing_speed", train.friction.smoothing_speed},
      {path + ".inertia", train.inertia}};
  for (const auto& [field, value] : numbers)
    if (!std::isfinite(value)) return Fail(error, field + ": must be a finite number" + Got(value));
  if (!(train.motoring_efficiency > 0 && train.motoring_efficiency <= 1)) {
    return Fail(error, path + ".motoring_efficiency: must be in (0, 1] (grid to rope)" +
                           Got(train.motoring_efficiency));
  }
  // A negative loss or inertia would let the drive make energy.
  const std::pair<const char*, double> non_negative[] = {
      {".copper_loss: must be >= 0 [W/N^2]", train.copper_loss},
      {".friction.coulomb: must be >= 0 [N]", train.friction.coulomb},
      {".friction.viscous: must be >= 0 [N s/m]", train.friction.viscous},
      {".inertia: must be >= 0 [kg]", train.inertia}};
  for (const auto& [what, value] : non_negative)
    if (value < 0) return Fail(error, path + what + Got(value));
  if (!(train.friction.smoothing_speed > 0)) {
    return Fail(error, path + ".friction.smoothing_speed: must be > 0 [m/s] (the speed below "
                              "which Coulomb friction is smoothed)" +
                           Got(train.friction.smoothing_speed));
  }
  return true;
}

}  // namespace

bool DriveModelIsValid(const Scenario& scenario, std::string* error) {
  const Drives& drives = scenario.drives;
  if (!DriveTrainIsValid(drives.trolley, "drives.trolley", error) ||
      !DriveTrainIsValid(drives.hoist, "drives.hoist", error))
    return false;
  if (!std::isfinite(drives.auxiliary_power) || drives.auxiliary_power < 0) {
    return Fail(error, "drives.auxiliary_power: must be a finite number >= 0 [W]" +
                           Got(drives.auxiliary_power));
  }
  const double peak_weight = scenario.objective.peak_weight;
  if (!std::isfinite(peak_weight) || peak_weight < 0) {
    return Fail(error, "objective.peak_weight: must be a finite number >= 0 [J/W]" +
                           Got(peak_weight));
  }
  return true;
}

bool GridPowerLeavesAMove(const Scenario& scenario, std::string* error) {
  const std::optional<double>& grid_power = scenario.limits.grid_power;
  if (!grid_power.has_value()) return true;
  // At rest the hoist still holds the payload: its copper loss, R_H (m2 g)^2 / eta_m, and the
  // auxiliaries are drawn even by the slowest move.
  const DriveTrain& hoist = scenario.drives.hoist;
  const double weight = scenario.crane.payload_mass * scenario.crane.gravity;
  const double holding = hoist.copper_loss * weight * weight / hoist.motoring_efficiency;
  const double at_rest = scenario.drives.auxiliary_power + holding;
  if (*grid_power > at_rest) return true;
  return Fail(error, "limits.grid_power: must exceed what the crane draws at rest, " +
                         ComputedNumber(at_rest) +
                         " W (drives.auxiliary_power plus the hoist's copper loss holding the "
                         "payload)" + Got(*grid_power));
}

}  // namespace stsopt
