#include "util/human_units.h"

#include <cmath>

#include "util/format.h"

namespace stsopt::util {
namespace {

// The larger unit from `threshold` SI units up: below, its numbers would start with 0.00.
Unit Choose(double reference, double threshold, Unit large, Unit si) {
  return std::fabs(reference) >= threshold ? large : si;
}

}  // namespace

Unit EnergyUnitFor(double reference) { return Choose(reference, 3.6e3, {"kWh", 3.6e6}, {"J", 1}); }

Unit PowerUnitFor(double reference) { return Choose(reference, 1e3, {"kW", 1e3}, {"W", 1}); }

Unit ForceUnitFor(double reference) { return Choose(reference, 1e3, {"kN", 1e3}, {"N", 1}); }

std::string FormatNumberIn(double si_amount, const Unit& unit) {
  return Format("%.4g", si_amount / unit.si);
}

std::string FormatIn(double si_amount, const Unit& unit) {
  return FormatNumberIn(si_amount, unit) + " " + unit.name;
}

std::string FormatEnergy(double joules, const Unit& unit) { return FormatIn(joules, unit); }

std::string FormatPower(double watts, const Unit& unit) { return FormatIn(watts, unit); }

}  // namespace stsopt::util
