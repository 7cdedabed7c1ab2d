// The drives between the grid and the crane (issue 12): what each drive's motor delivers, what
// it loses and what the grid then supplies, from the crane's state and its two inputs. The
// inputs stay the forces on the crane (F_T on the trolley, F_H the rope tension), so the
// crane's dynamics (crane_model.h) are unchanged; the motor's own force adds what its
// mechanism takes: F_M = F + inertia * a + f(v), with v and a the mechanism's speed and
// acceleration (the trolley's dx_T/dt, the drum's rope speed -dl/dt). For a given motor force
// the crane then moves as if the inertia were added to it. Templated for AutoDiff.
#pragma once

#include <cmath>

#include "model/crane_model.h"
#include "stsopt/scenario.h"

namespace stsopt::model {

// f(v) = coulomb v / sqrt(v^2 + eps^2) + viscous v: odd in v, so f(v) v >= 0 always.
template <class T>
T FrictionForce(const DriveFriction& friction, const T& v) {
  using std::sqrt;
  T force = T(friction.viscous) * v;
  if (friction.coulomb != 0.0) {
    const double eps = friction.smoothing_speed;
    force += T(friction.coulomb) * v / sqrt(v * v + T(eps * eps));
  }
  return force;
}

// One drive's power flow at an instant [W], motor side; Electrical() is what its converter
// exchanges with the DC bus: > 0 motoring, < 0 regenerating.
template <class T>
struct DriveFlow {
  T speed = T(0.0);        // v [m/s]
  T motor_force = T(0.0);  // F_M [N]
  T mechanical = T(0.0);   // F v: the paper's P_T = F_T dx_T/dt, P_H = -F_H dl/dt
  T friction = T(0.0);     // f(v) v >= 0
  T inertia = T(0.0);      // inertia a v = d/dt (inertia v^2 / 2)
  T copper = T(0.0);       // copper_loss F_M^2 >= 0
  // F_M v + copper_loss F_M^2.
  T Electrical() const { return mechanical + friction + inertia + copper; }
};

template <class T>
DriveFlow<T> FlowOf(const DriveTrain& train, const T& force, const T& speed, const T& accel) {
  DriveFlow<T> flow;
  flow.speed = speed;
  const T friction_force = FrictionForce(train.friction, speed);
  flow.motor_force = force + T(train.inertia) * accel + friction_force;
  flow.mechanical = force * speed;
  flow.friction = friction_force * speed;
  flow.inertia = T(train.inertia) * accel * speed;
  flow.copper = T(train.copper_loss) * flow.motor_force * flow.motor_force;
  return flow;
}

// Both drives' flows at a motion (the time and spatial states share these components).
template <class T>
void DriveFlows(const CraneParameters& crane, const Drives& drives, const T& speed, const T& rope,
                const T& rope_rate, const T& sway, const T& sway_rate, const T& trolley_force,
                const T& hoist_force, DriveFlow<T>* flows) {
  using std::sin;
  const Accelerations<T> a = ComputeAccelerations(crane, rope, rope_rate, sway, sway_rate,
                                                  trolley_force, hoist_force);
  // The trolley's own equation: m1 d2x_T/dt2 = F_T + F_H sin(theta).
  const T trolley_accel = (trolley_force + hoist_force * sin(sway)) / crane.trolley_mass;
  const T trolley_speed = TrolleySpeed(speed, rope, rope_rate, sway, sway_rate);
  flows[kTrolleyDrive] = FlowOf(drives.trolley, trolley_force, trolley_speed, trolley_accel);
  // The drum hauls in at -dl/dt against the tension F_H.
  flows[kHoistDrive] = FlowOf(drives.hoist, hoist_force, T(-rope_rate), T(-a.rope));
}

// At a spatial (or time-phase) state s and inputs u.
template <class T>
void SpatialDriveFlows(const CraneParameters& crane, const Drives& drives, const T* s, const T* u,
                       DriveFlow<T>* flows) {
  DriveFlows(crane, drives, s[kSpatialSpeed], s[kSpatialRope], s[kSpatialRopeRate],
             s[kSpatialSway], s[kSpatialSwayRate], u[kTrolleyForce], u[kHoistForce], flows);
}

// The scenario's efficiencies of drive d.
inline double MotoringEfficiency(const Scenario& scenario, int drive) {
  return scenario.drives.train(drive).motoring_efficiency;
}
inline double RegenerationEfficiency(const Scenario& scenario, int drive) {
  return drive == kTrolleyDrive ? scenario.regeneration.trolley : scenario.regeneration.hoist;
}

// Every drive's lossless, the efficiencies aside: the paper's energy model.
inline bool LosslessDrives(const Drives& drives) {
  return drives.trolley.Lossless() && drives.hoist.Lossless();
}

// A point's power balance [W]: each drive's grid power, and where the power goes.
struct PowerBalance {
  double drive_grid[kNumDrives] = {};   // what each drive draws from the grid (< 0: feeds back)
  double mechanical[kNumDrives] = {};   // into the crane (F v)
  double friction = 0.0, copper = 0.0;  // both drives' losses
  double inertia = 0.0;                 // into the drives' own kinetic energy
  double conversion = 0.0;              // lost to the efficiencies: grid minus converter power
  double auxiliary = 0.0;
  double grid = 0.0;                    // P_grid: both drives and the auxiliaries
};

// At a time-model motion (as the replay's samples hold it) with inputs F_T, F_H.
PowerBalance PowerBalanceAt(const Scenario& scenario, double speed, double rope, double rope_rate,
                            double sway, double sway_rate, double trolley_force,
                            double hoist_force);

// The kinetic energy of the drives' own inertia at a motion [J].
double DriveKineticEnergy(const Scenario& scenario, double speed, double rope, double rope_rate,
                          double sway, double sway_rate);

}  // namespace stsopt::model
