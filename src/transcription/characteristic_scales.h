// The units in which the NLP solver sees a scenario. Every scale is built from the scenario's
// own dimensional quantities (lengths, masses, force limits), so a scenario restated in other
// units, or a geometrically similar crane, gives the solver the same numbers (tested). This is
// the one place where physics meets numerics: the transcription asks it for the size of each
// variable and row, and nlp::ScaledProblem applies the result.
#pragma once

#include "model/crane_model.h"
#include "stsopt/scenario.h"

namespace stsopt::transcription {

struct CharacteristicScales {
  double length = 1.0;  // [m] the larger of the travel and the rail height
  double time = 1.0;    // [s] the fast guess's transfer time (GuessTimingOf)
  // [N] trolley: the larger magnitude of its force limits; hoist: the payload's weight, which
  // it carries the whole move.
  double force[model::kNumInputs] = {1.0, 1.0};
  double energy = 1.0;  // [J] (m1 + m2) V^2: the kinetic energy of the move at its typical speed

  double speed() const { return length / time; }
  // The size of spatial state `component` (model::SpatialState), in its SI unit.
  double State(int component) const;
  double Input(int input) const { return force[input]; }
  double Power(int drive) const { return force[drive] * speed(); }  // [W]
  double GridPower() const { return Power(model::kTrolleyDrive) + Power(model::kHoistDrive); }
  // The collocation row of `component`, h (dx_p ds/dx_p - f): a length times a rate.
  double CollocationRow(int component) const { return length * State(component) / time; }

  double sway = 0.1;  // [rad] limits.sway_angle
};

// `transfer_time` [s]: the fast guess's (GuessTimingOf, EstimatedTransferTime), also where a
// resolution bound starts the guess slower.
CharacteristicScales CharacteristicScalesOf(const Scenario& scenario, double transfer_time);

}  // namespace stsopt::transcription
