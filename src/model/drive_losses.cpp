#include "model/drive_losses.h"

namespace stsopt::model {

PowerBalance PowerBalanceAt(const Scenario& scenario, double speed, double rope, double rope_rate,
                            double sway, double sway_rate, double trolley_force,
                            double hoist_force) {
  DriveFlow<double> flows[kNumDrives];
  DriveFlows(scenario.crane, scenario.drives, speed, rope, rope_rate, sway, sway_rate,
             trolley_force, hoist_force, flows);
  PowerBalance balance;
  for (int d = 0; d < kNumDrives; ++d) {
    const double electrical = flows[d].Electrical();
    balance.drive_grid[d] = SuppliedPower(electrical, RegenerationEfficiency(scenario, d),
                                          MotoringEfficiency(scenario, d));
    balance.mechanical[d] = flows[d].mechanical;
    balance.friction += flows[d].friction;
    balance.copper += flows[d].copper;
    balance.inertia += flows[d].inertia;
    balance.conversion += balance.drive_grid[d] - electrical;
  }
  balance.auxiliary = scenario.drives.auxiliary_power;
  balance.grid = balance.drive_grid[kTrolleyDrive] + balance.drive_grid[kHoistDrive] +
                 balance.auxiliary;
  return balance;
}

double DriveKineticEnergy(const Scenario& scenario, double speed, double rope, double rope_rate,
                          double sway, double sway_rate) {
  const double trolley = TrolleySpeed(speed, rope, rope_rate, sway, sway_rate);
  return 0.5 * scenario.drives.trolley.inertia * trolley * trolley +
         0.5 * scenario.drives.hoist.inertia * rope_rate * rope_rate;
}

}  // namespace stsopt::model
