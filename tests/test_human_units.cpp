// The one rule for the units people read (util/human_units): kWh, kW and kN at crane scale,
// J, W and N at lab scale, chosen from the magnitude.
#include <gtest/gtest.h>

#include <string>

#include "util/human_units.h"

namespace stsopt::util {
namespace {

TEST(HumanUnits, EnergyInKilowattHoursFromOneThousandthOfOne) {
  EXPECT_STREQ(EnergyUnitFor(0.1952).name, "J");       // the paper scenario
  EXPECT_STREQ(EnergyUnitFor(3599.0).name, "J");       // would read 0.0009998 kWh
  EXPECT_STREQ(EnergyUnitFor(3600.0).name, "kWh");     // 0.001 kWh
  EXPECT_STREQ(EnergyUnitFor(-1.55e7).name, "kWh");    // a regenerating 65 t discharge
  EXPECT_DOUBLE_EQ(EnergyUnitFor(1e7).si, 3.6e6);
  EXPECT_DOUBLE_EQ(EnergyUnitFor(1.0).si, 1.0);
}

TEST(HumanUnits, PowerAndForceInKiloFromOneThousand) {
  EXPECT_STREQ(PowerUnitFor(999.0).name, "W");
  EXPECT_STREQ(PowerUnitFor(-1000.0).name, "kW");
  EXPECT_DOUBLE_EQ(PowerUnitFor(5e5).si, 1e3);
  EXPECT_STREQ(ForceUnitFor(8.0).name, "N");  // the paper's hoist force limit
  EXPECT_STREQ(ForceUnitFor(999.9).name, "N");
  EXPECT_STREQ(ForceUnitFor(-6e4).name, "kN");
  EXPECT_DOUBLE_EQ(ForceUnitFor(5.2e5).si, 1e3);
}

TEST(HumanUnits, FourSignificantDigitsInTheUnit) {
  EXPECT_EQ(FormatIn(-1.5532788e7, EnergyUnitFor(1.5e7)), "-4.315 kWh");  // 1.5532788e7 / 3.6e6
  EXPECT_EQ(FormatIn(0.19524, EnergyUnitFor(0.19524)), "0.1952 J");
  EXPECT_EQ(FormatNumberIn(549000.0, PowerUnitFor(549000.0)), "549");
  EXPECT_EQ(FormatPower(1234.0, PowerUnitFor(1234.0)), "1.234 kW");
  EXPECT_EQ(FormatEnergy(7.2e6, EnergyUnitFor(7.2e6)), "2 kWh");
}

}  // namespace
}  // namespace stsopt::util
