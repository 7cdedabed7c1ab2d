// The crane, the regeneration, alpha, the objective's scales and the drive model.
#include <string>
#include <utility>

#include "checks.h"
#include "scenario/drive_checks.h"
#include "scenario/storage_checks.h"
#include "validation_messages.h"

namespace stsopt::scenario_checks {

using validation::ComputedNumber;
using validation::Fail;
using validation::FormatNumber;
using validation::Got;

bool ModelIsValid(const Scenario& s, std::string* error) {
  if (!(s.crane.trolley_mass > 0)) {
    return Fail(error, "crane.trolley_mass: must be > 0" + Got(s.crane.trolley_mass));
  }
  if (!(s.crane.payload_mass > 0)) {
    return Fail(error, "crane.payload_mass: must be > 0" + Got(s.crane.payload_mass));
  }
  if (!(s.crane.gravity > 0))
    return Fail(error, "crane.gravity: must be > 0" + Got(s.crane.gravity));
  const std::pair<const char*, double> gammas[] = {{"regeneration.trolley", s.regeneration.trolley},
                                                   {"regeneration.hoist", s.regeneration.hoist}};
  for (const auto& [path, gamma] : gammas) {
    if (gamma < 0 || gamma > 1) {
      return Fail(error, std::string(path) + ": must be in [0, 1]" + Got(gamma));
    }
  }
  if (s.alpha == 0) {
    return Fail(error,
                "alpha: must be in (0, 1]; at alpha = 0 only energy counts and moving "
                "slower is always cheaper, so there is no optimum (got 0)");
  }
  if (s.alpha < 0 || s.alpha > 1) return Fail(error, "alpha: must be in (0, 1]" + Got(s.alpha));
  if (!(s.objective.time_scale > 0)) {
    return Fail(error, "objective.time_scale: must be > 0 [s]" + Got(s.objective.time_scale));
  }
  if (!(s.objective.energy_scale > 0)) {
    return Fail(error, "objective.energy_scale: must be > 0 [J]" + Got(s.objective.energy_scale));
  }
  if (s.drives.speed_loop_bandwidth < 0) {
    return Fail(error, "drives.speed_loop_bandwidth: must be >= 0 [rad/s] (0: no speed loops)" +
                           Got(s.drives.speed_loop_bandwidth));
  }
  if (!DriveModelIsValid(s, error) || !StorageIsValid(s, error)) return false;
  return true;
}

}  // namespace stsopt::scenario_checks
