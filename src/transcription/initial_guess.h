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

// [s] How long the guess takes: a half-cosine speed profile whose peak acceleration is 80 % of
// what the weaker direction of the trolley drive gives trolley and payload together.
double EstimatedTransferTime(const Scenario& scenario);

class InitialGuess {
 public:
  explicit InitialGuess(const Scenario& scenario);
  GuessPoint At(double x) const;
  double transfer_time() const { return transfer_time_; }

 private:
  GuessPoint Pointwise(double x) const;  // everything but the integrated energies
  double Depth(double x) const;

  const Scenario& scenario_;
  double transfer_time_ = 0.0;
  std::vector<double> table_x_, table_trolley_energy_, table_hoist_energy_;
};

}  // namespace stsopt::transcription
