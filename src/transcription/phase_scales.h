// The sizes in which the NLP solver sees a phase's variables (nlp::ScaledProblem), each from
// the characteristic scales (characteristic_scales.h) of what it holds.
#pragma once

#include <vector>

#include "transcription/characteristic_scales.h"
#include "transcription/spatial_stages.h"
#include "transcription/time_stages.h"

namespace stsopt::transcription {

// The size of time-phase state `component` (0..kNumTimePhaseStates - 1) in its SI unit: a
// spatial state's, and x_p a length.
double TimeStateScale(const CharacteristicScales& units, int component);

// The scales of the phase's states, inputs and epigraph values into `scales` (sized to the NLP).
void SetSpatialPhaseScales(const SpatialStages& stages, const CharacteristicScales& units,
                           std::vector<double>* scales);
// The same for a time phase, and its interval durations.
void SetTimePhaseScales(const TimeStages& stages, const CharacteristicScales& units,
                        std::vector<double>* scales);

}  // namespace stsopt::transcription
