#include "model/crane_model.h"

namespace stsopt::model {

double MechanicalEnergy(const CraneParameters& p, const double* x) {
  const double trolley_speed =
      TrolleySpeed(x[kSpeed], x[kRope], x[kRopeRate], x[kSway], x[kSwayRate]);
  const double kinetic = 0.5 * p.trolley_mass * trolley_speed * trolley_speed +
                         0.5 * p.payload_mass * (x[kSpeed] * x[kSpeed] + x[kDepthRate] * x[kDepthRate]);
  const double potential = -p.payload_mass * p.gravity * x[kDepth];  // depth grows downwards
  return kinetic + potential;
}

}  // namespace stsopt::model
