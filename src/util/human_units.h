// Numbers for people: energies in kWh, powers in kW and forces in kN at crane scale, J, W and N
// at lab scale. Files stay SI; only what is printed or drawn goes through here, and this is
// the one place that decides the unit from the magnitude.
#pragma once

#include <string>

namespace stsopt::util {

// A unit for people: one `name` is `si` SI units (1 kWh = 3.6e6 J).
struct Unit {
  const char* name;
  double si;
};
using EnergyUnit = Unit;
using PowerUnit = Unit;

// The unit for values of the size of `reference` (any sign) [J, W, N]: kWh from 3.6 kJ
// (0.001 kWh) up, else J; kW from 1 kW, else W; kN from 1 kN, else N.
Unit EnergyUnitFor(double reference);
Unit PowerUnitFor(double reference);
Unit ForceUnitFor(double reference);

// "12.35 kWh": four significant digits and the unit's name.
std::string FormatIn(double si_amount, const Unit& unit);
std::string FormatEnergy(double joules, const Unit& unit);
std::string FormatPower(double watts, const Unit& unit);
// The number alone, for a table whose header names the unit.
std::string FormatNumberIn(double si_amount, const Unit& unit);

}  // namespace stsopt::util
