// Paper-sized drives with every loss on, for the tests of the drive model (issue 12).
#pragma once

#include "stsopt/scenario.h"

namespace stsopt {

// Both drives alike: `efficiency` motoring, R_eq `copper`, `friction`, `inertia` [kg], and
// `auxiliary` W of auxiliaries.
inline Scenario WithLossyDrives(Scenario s, double efficiency, double copper,
                                DriveFriction friction, double inertia, double auxiliary) {
  for (DriveTrain* train : {&s.drives.trolley, &s.drives.hoist})
    *train = {efficiency, copper, friction, inertia};
  s.drives.auxiliary_power = auxiliary;
  return s;
}

}  // namespace stsopt
