// Numbers for people: energies in kWh and powers in kW at crane scale, J and W at lab scale.
// Files stay SI; only what is printed goes through here.
#pragma once

#include <string>

namespace stsopt::util {

// Energy unit for values of the size of `reference` [J]: kWh from 3.6 kJ (0.001 kWh) up, else J.
struct EnergyUnit {
  const char* name;
  double joules;  // one unit in J
};
EnergyUnit EnergyUnitFor(double reference);
std::string FormatEnergy(double joules, const EnergyUnit& unit);

// Power unit likewise: kW from 1 kW up, else W.
struct PowerUnit {
  const char* name;
  double watts;
};
PowerUnit PowerUnitFor(double reference);
std::string FormatPower(double watts, const PowerUnit& unit);

}  // namespace stsopt::util
