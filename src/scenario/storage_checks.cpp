#include "scenario/storage_checks.h"

#include <cmath>
#include <utility>

#include "validation_messages.h"

namespace stsopt {

using validation::FormatNumber;
using validation::Fail;
using validation::Got;

bool StorageIsValid(const Scenario& scenario, std::string* error) {
  if (!scenario.drives.storage) return true;
  const DcBusStorage& storage = *scenario.drives.storage;
  const double final_charge = storage.RequiredFinalCharge();
  const std::pair<const char*, double> numbers[] = {
      {"drives.storage.capacity", storage.capacity},
      {"drives.storage.power", storage.power},
      {"drives.storage.efficiency", storage.efficiency},
      {"drives.storage.initial_charge", storage.initial_charge},
      {"drives.storage.final_charge", final_charge}};
  for (const auto& [field, value] : numbers) {
    if (!std::isfinite(value))
      return Fail(error, field + std::string(": must be a finite number") + Got(value));
  }
  if (!(storage.capacity > 0))
    return Fail(error, "drives.storage.capacity: must be > 0 [J]" + Got(storage.capacity));
  if (!(storage.power > 0)) {
    return Fail(error, "drives.storage.power: must be > 0 [W] (the largest charging and "
                       "discharging power)" + Got(storage.power));
  }
  if (!(storage.efficiency > 0 && storage.efficiency <= 1)) {
    return Fail(error, "drives.storage.efficiency: must be in (0, 1] (the round trip)" +
                           Got(storage.efficiency));
  }
  const std::pair<const char*, double> charges[] = {
      {"drives.storage.initial_charge", storage.initial_charge},
      {"drives.storage.final_charge", final_charge}};
  for (const auto& [field, value] : charges) {
    if (value < 0 || value > storage.capacity) {
      return Fail(error, field + std::string(": must be in [0, drives.storage.capacity = ") +
                             FormatNumber(storage.capacity) + "] [J]" + Got(value));
    }
  }
  return true;
}

}  // namespace stsopt
