// A motion that roughly does the job, to start the NLP solver from: the payload follows a
// half-cosine speed profile in time and is lifted to the middle of the free band above every
// stack before it gets there. It does not satisfy the dynamics; it only has to be sensible.
#pragma once

#include <vector>

#include "model/crane_model.h"
#include "stsopt/scenario.h"

namespace stsopt::transcription {

struct GuessPoint {
  double state[model::kNumSpatialStates];
  double input[model::kNumInputs];
  double aux[model::kNumDrives];  // epigraph variables z_T, z_H
};

// How the guess moves: in what time, and how steeply it lifts the payload before a stack.
struct GuessTiming {
  // [s] A half-cosine speed profile whose peak acceleration is 80 % of what the weaker
  // direction of the trolley drive gives trolley and payload together, or longer where that
  // keeps the speeds within 80 % of limits.trolley_speed and hoist_speed.
  double transfer_time = 0.0;
  // [m/m] |dy_p/dx_p| next to a stack: 4 (h - min_depth) / L, or gentler where that keeps the
  // hoist speed within 80 % of limits.hoist_speed.
  double lift_slope = 0.0;
};
GuessTiming GuessTimingOf(const Scenario& scenario);

// [s] GuessTimingOf(scenario).transfer_time, also the NLP's time scale.
double EstimatedTransferTime(const Scenario& scenario);

// [s] The duration, from timing's (the fast move) to 100 times that, at which the guess's
// motion, stretched in time, costs the least by the scenario's own objective. It is the fast
// move's own, or close to it, where the `objective` block makes alpha meaningful (measured:
// the presets' at alpha 0.5-0.99, 1.24 times it at 0.1); without the block at crane scale it
// is minutes (tests/data/real40t-unit.json: 442 s at alpha 0.5, 19 s fast). The objective
// includes objective.peak_weight's price of the guess's peak grid power. Exactly the fast move
// (or 100 times it) where the least cost is there.
double ObjectiveTransferTime(const Scenario& scenario, const GuessTiming& timing);

class InitialGuess {
 public:
  explicit InitialGuess(const Scenario& scenario);  // at GuessTimingOf(scenario)
  InitialGuess(const Scenario& scenario, const GuessTiming& timing);
  GuessPoint At(double x) const;
  double transfer_time() const { return timing_.transfer_time; }

 private:
  GuessPoint Pointwise(double x) const;  // everything but the integrated energies

  const Scenario& scenario_;
  GuessTiming timing_;
  std::vector<double> table_x_, table_trolley_energy_, table_hoist_energy_;
};

}  // namespace stsopt::transcription
