#include "util/human_units.h"

#include <cmath>

#include "util/format.h"

namespace stsopt::util {

EnergyUnit EnergyUnitFor(double reference) {
  if (std::fabs(reference) >= 3.6e3) return {"kWh", 3.6e6};
  return {"J", 1.0};
}

std::string FormatEnergy(double joules, const EnergyUnit& unit) {
  return Format("%.4g %s", joules / unit.joules, unit.name);
}

PowerUnit PowerUnitFor(double reference) {
  if (std::fabs(reference) >= 1e3) return {"kW", 1e3};
  return {"W", 1.0};
}

std::string FormatPower(double watts, const PowerUnit& unit) {
  return Format("%.4g %s", watts / unit.watts, unit.name);
}

}  // namespace stsopt::util
