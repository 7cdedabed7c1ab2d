// The cart-pendulum crane with hoisting (paper eq. 1) and its drive powers (eq. 5).
// Written once, templated on the scalar so that automatic differentiation can run through it.
// The model knows nothing of how it is discretized.
#pragma once

#include <cmath>

#include "stsopt/scenario.h"

namespace stsopt::model {

// Time-domain state, paper eq. 1.
enum TimeState { kPosition, kSpeed, kDepth, kDepthRate, kRope, kRopeRate, kSway, kSwayRate,
                 kNumTimeStates };

// Spatial state: x_p is the independent variable, time and the two energies are states.
enum SpatialState { kTime, kSpatialSpeed, kSpatialDepth, kSpatialDepthRate, kSpatialRope,
                    kSpatialRopeRate, kSpatialSway, kSpatialSwayRate, kTrolleyEnergy, kHoistEnergy,
                    kNumSpatialStates };

enum Input { kTrolleyForce, kHoistForce, kNumInputs };
enum Drive { kTrolleyDrive, kHoistDrive, kNumDrives };

// Second derivatives of the generalized coordinates. Only the motion enters, never x_p itself,
// so the time and spatial models share this one definition.
template <class T>
struct Accelerations {
  T payload_x, payload_y, rope, sway;
};

template <class T>
Accelerations<T> ComputeAccelerations(const CraneParameters& p, const T& rope, const T& rope_rate,
                                      const T& sway, const T& sway_rate, const T& trolley_force,
                                      const T& hoist_force) {
  using std::cos;
  using std::sin;
  const T s = sin(sway);
  const T c = cos(sway);
  // Trolley-side force per trolley mass: drive force plus the rope's horizontal pull.
  const T trolley_term = (trolley_force + hoist_force * s) / p.trolley_mass;
  Accelerations<T> a;
  a.payload_x = -hoist_force * s / p.payload_mass;
  a.payload_y = -hoist_force * c / p.payload_mass + p.gravity;
  a.rope = rope * sway_rate * sway_rate + p.gravity * c - hoist_force / p.payload_mass -
           s * trolley_term;
  a.sway = -(T(2.0) * rope_rate * sway_rate + p.gravity * s + c * trolley_term) / rope;
  return a;
}

// dx/dt = f(x, u), paper eq. 1.
template <class T>
void TimeDynamics(const CraneParameters& p, const T* x, const T* u, T* dxdt) {
  const Accelerations<T> a = ComputeAccelerations(p, x[kRope], x[kRopeRate], x[kSway],
                                                  x[kSwayRate], u[kTrolleyForce], u[kHoistForce]);
  dxdt[kPosition] = x[kSpeed];
  dxdt[kSpeed] = a.payload_x;
  dxdt[kDepth] = x[kDepthRate];
  dxdt[kDepthRate] = a.payload_y;
  dxdt[kRope] = x[kRopeRate];
  dxdt[kRopeRate] = a.rope;
  dxdt[kSway] = x[kSwayRate];
  dxdt[kSwayRate] = a.sway;
}

// dx_T/dt, the trolley at x_T = x_p - l sin(theta) from the payload's speed dx_p.
template <class T>
T TrolleySpeed(const T& speed, const T& rope, const T& rope_rate, const T& sway,
               const T& sway_rate) {
  using std::cos;
  using std::sin;
  return speed - sin(sway) * rope_rate - rope * cos(sway) * sway_rate;
}

// P_T = F_T * dx_T/dt.
template <class T>
T TrolleyPower(const T& speed, const T& rope, const T& rope_rate, const T& sway,
               const T& sway_rate, const T& trolley_force) {
  return trolley_force * TrolleySpeed(speed, rope, rope_rate, sway, sway_rate);
}

// P_H = -F_H * dl/dt: paying out rope (dl > 0) under tension gives power back.
template <class T>
T HoistPower(const T& rope_rate, const T& hoist_force) {
  return -hoist_force * rope_rate;
}

// What the grid supplies for a converter power `power` (> 0 motoring, < 0 regenerating):
// power / motoring while motoring, gamma power while regenerating; the paper's max(P, gamma P)
// with motoring 1. The NLP holds it as the two linear bounds z >= P / eta_m and z >= gamma P,
// whose max it is since 1 / eta_m >= 1 >= gamma (epigraph_rows.h).
inline double SuppliedPower(double power, double gamma, double motoring = 1.0) {
  return power >= 0.0 ? power / motoring : gamma * power;
}

// Spatial model, paper eq. 12 and 15: dx_p * s' = f(s, u, z), with s' = ds/dx_p and
// z = (z_T, z_H). Kept implicit, the two sides apart, because dx_p vanishes at both rest points.
template <class T>
void SpatialLeftSide(const T& speed, const T* ds_dx, T* left) {
  for (int i = 0; i < kNumSpatialStates; ++i) left[i] = speed * ds_dx[i];
}

template <class T>
void SpatialRightSide(const CraneParameters& p, const T* s, const T* u, const T* z, T* f) {
  const Accelerations<T> a = ComputeAccelerations(p, s[kSpatialRope], s[kSpatialRopeRate],
                                                  s[kSpatialSway], s[kSpatialSwayRate],
                                                  u[kTrolleyForce], u[kHoistForce]);
  f[kTime] = T(1.0);
  f[kSpatialSpeed] = a.payload_x;
  f[kSpatialDepth] = s[kSpatialDepthRate];
  f[kSpatialDepthRate] = a.payload_y;
  f[kSpatialRope] = s[kSpatialRopeRate];
  f[kSpatialRopeRate] = a.rope;
  f[kSpatialSway] = s[kSpatialSwayRate];
  f[kSpatialSwayRate] = a.sway;
  f[kTrolleyEnergy] = z[kTrolleyDrive];
  f[kHoistEnergy] = z[kHoistDrive];
}

// dx_T/dt at a spatial state.
template <class T>
T SpatialTrolleySpeed(const T* s) {
  return TrolleySpeed(s[kSpatialSpeed], s[kSpatialRope], s[kSpatialRopeRate], s[kSpatialSway],
                      s[kSpatialSwayRate]);
}

// Drive powers at a spatial state.
template <class T>
void SpatialPowers(const T* s, const T* u, T* power) {
  power[kTrolleyDrive] = TrolleyPower(s[kSpatialSpeed], s[kSpatialRope], s[kSpatialRopeRate],
                                      s[kSpatialSway], s[kSpatialSwayRate], u[kTrolleyForce]);
  power[kHoistDrive] = HoistPower(s[kSpatialRopeRate], u[kHoistForce]);
}

// Kinetic plus potential energy of trolley and payload (potential zero at the rail, y down).
double MechanicalEnergy(const CraneParameters& p, const double* time_state);

}  // namespace stsopt::model
