// The point functions of the collocation NLP: thin wrappers that give the model's equations
// fixed-size inputs (see point_function.h). The two bilinear ones carry their exact second
// derivatives written out, which is several times cheaper than nested forward AutoDiff
// (LeftSideFunction has 11 curved inputs, PowersFunction 7); tests/test_derivatives.cpp checks
// them against finite differences and against the AutoDiff Hessian.
#pragma once

#include <cmath>

#include "model/crane_model.h"
#include "model/drive_losses.h"
#include "stsopt/scenario.h"

namespace stsopt::transcription {

struct LeftSideFunction {  // [speed, ds/dx (10)] -> speed * ds/dx
  static constexpr int kInputs = 1 + model::kNumSpatialStates;
  static constexpr int kOutputs = model::kNumSpatialStates;
  template <class T>
  void operator()(const T* in, T* out) const { model::SpatialLeftSide(in[0], in + 1, out); }
  // sum_i w_i speed ds_i: constant, d2 / d speed d ds_i = w_i.
  void Hessian(const double*, const double* weights, double* lower) const {
    for (int i = 0; i < kOutputs; ++i) lower[(1 + i) * kInputs + 0] = weights[i];
  }
};

struct RightSideFunction {  // [state (10), inputs (2), z (2)] -> f
  static constexpr int kInputs = model::kNumSpatialStates + model::kNumInputs + model::kNumDrives;
  static constexpr int kOutputs = model::kNumSpatialStates;
  CraneParameters crane;
  template <class T>
  void operator()(const T* in, T* out) const {
    model::SpatialRightSide(crane, in, in + model::kNumSpatialStates,
                            in + model::kNumSpatialStates + model::kNumInputs, out);
  }
};

struct PowersFunction {  // [state (10), inputs (2)] -> (P_T, P_H)
  static constexpr int kInputs = model::kNumSpatialStates + model::kNumInputs;
  static constexpr int kOutputs = model::kNumDrives;
  template <class T>
  void operator()(const T* in, T* out) const {
    model::SpatialPowers(in, in + model::kNumSpatialStates, out);
  }
  // w_T F_T (v - sin(th) dl - l cos(th) dth) - w_H F_H dl, see model::TrolleyPower, HoistPower.
  void Hessian(const double* in, const double* weights, double* lower) const {
    constexpr int v = model::kSpatialSpeed, l = model::kSpatialRope, dl = model::kSpatialRopeRate,
                  th = model::kSpatialSway, dth = model::kSpatialSwayRate;
    constexpr int ft = model::kNumSpatialStates + model::kTrolleyForce;
    constexpr int fh = model::kNumSpatialStates + model::kHoistForce;
    static_assert(l < dl && dl < th && th < dth && dth < ft && ft < fh && v < l);
    auto at = [lower](int row, int col) -> double& { return lower[row * kInputs + col]; };
    const double w = weights[model::kTrolleyDrive], force = in[ft];
    const double s = std::sin(in[th]), c = std::cos(in[th]);
    const double rope = in[l], rope_rate = in[dl], sway_rate = in[dth];
    // d / d F_T of the trolley power, times w_T.
    at(ft, v) = w;
    at(ft, l) = -w * c * sway_rate;
    at(ft, dl) = -w * s;
    at(ft, th) = w * (rope * s * sway_rate - c * rope_rate);
    at(ft, dth) = -w * rope * c;
    // The sway's terms, times w_T F_T.
    const double wf = w * force;
    at(th, l) = wf * s * sway_rate;
    at(th, dl) = -wf * c;
    at(th, th) = wf * (s * rope_rate + rope * c * sway_rate);
    at(dth, l) = -wf * c;
    at(dth, th) = wf * rope * s;
    // Hoist: -w_H F_H dl.
    at(fh, dl) = -weights[model::kHoistDrive];
  }
};

// [state (10), inputs (2)] -> (P_T, P_H, e_T, e_H): the mechanical powers, for the power
// limits, and each drive's converter power e with its losses (model/drive_losses.h), for the
// epigraph. Only for drives with losses; lossless ones use PowersFunction, whose e is P.
struct DrivePowersFunction {
  static constexpr int kInputs = model::kNumSpatialStates + model::kNumInputs;
  static constexpr int kOutputs = 2 * model::kNumDrives;
  CraneParameters crane;
  Drives drives;
  template <class T>
  void operator()(const T* in, T* out) const {
    model::DriveFlow<T> flows[model::kNumDrives];
    model::SpatialDriveFlows(crane, drives, in, in + model::kNumSpatialStates, flows);
    for (int d = 0; d < model::kNumDrives; ++d) {
      out[d] = flows[d].mechanical;
      out[model::kNumDrives + d] = flows[d].Electrical();
    }
  }
};

// [dx_p, l, dl, theta, dtheta] -> dx_T/dt, for limits.trolley_speed. Four curved inputs:
// nested AutoDiff is cheap enough here.
struct TrolleySpeedFunction {
  static constexpr int kInputs = 5;
  static constexpr int kOutputs = 1;
  static constexpr int kStates[kInputs] = {model::kSpatialSpeed, model::kSpatialRope,
                                           model::kSpatialRopeRate, model::kSpatialSway,
                                           model::kSpatialSwayRate};
  template <class T>
  void operator()(const T* in, T* out) const {
    out[0] = model::TrolleySpeed(in[0], in[1], in[2], in[3], in[4]);
  }
};

}  // namespace stsopt::transcription
