// The initial guess (initial_guess.h) on the spatial phase's nodes: the guess is a function of
// x_p, as the spatial phase is, so each node takes it at its own position.
#pragma once

#include <vector>

#include "transcription/initial_guess.h"
#include "transcription/spatial_stages.h"

namespace stsopt::transcription {

// Writes the phase's states, inputs (the interval's middle) and epigraph values (their own
// nodes) into x (sized to the NLP).
void SetSpatialGuess(const SpatialStages& stages, const InitialGuess& guess,
                     std::vector<double>* x);

}  // namespace stsopt::transcription
