#include "transcription/characteristic_scales.h"

#include <algorithm>
#include <cmath>

namespace stsopt::transcription {

double CharacteristicScales::State(int component) const {
  switch (component) {
    case model::kTime: return time;
    case model::kSpatialSpeed:
    case model::kSpatialDepthRate:
    case model::kSpatialRopeRate: return speed();
    case model::kSpatialDepth:
    case model::kSpatialRope: return length;
    case model::kSpatialSway: return sway;
    case model::kSpatialSwayRate: return sway / time;
    case model::kTrolleyEnergy:
    case model::kHoistEnergy: return energy;
    default: return 1.0;
  }
}

CharacteristicScales CharacteristicScalesOf(const Scenario& scenario, double transfer_time) {
  CharacteristicScales scales;
  scales.length = std::max(std::fabs(scenario.end.x - scenario.start.x), scenario.rail_height);
  scales.time = transfer_time;
  const Limits& limits = scenario.limits;
  // Measured on the paper scenario and a 40 t / 50 m crane at alpha 0.01-0.99: these choices
  // (hoist by the weight, energies by the kinetic scale) took 738 cold iterations over six
  // cases where the force limits and F L took 1576.
  scales.force[model::kTrolleyForce] =
      std::max(std::fabs(limits.trolley_force.min), std::fabs(limits.trolley_force.max));
  scales.force[model::kHoistForce] = scenario.crane.payload_mass * scenario.crane.gravity;
  scales.energy =
      (scenario.crane.trolley_mass + scenario.crane.payload_mass) * scales.speed() * scales.speed();
  scales.sway = limits.sway_angle;
  return scales;
}

}  // namespace stsopt::transcription
