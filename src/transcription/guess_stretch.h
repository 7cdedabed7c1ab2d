// The initial guess's timing under a resolution bound: stretched toward the objective's own
// duration as far as the bound lets every interval of the guess go (CollocationProblem's guess).
#pragma once

#include <initializer_list>

#include "stsopt/scenario.h"
#include "transcription/initial_guess.h"
#include "transcription/spatial_stages.h"
#include "transcription/time_stages.h"

namespace stsopt::transcription {

// The guess's timing for a problem with a resolution bound of `periods`: stretched toward the
// objective's own duration (ObjectiveTransferTime), as far as the bound lets every interval
// of the guess go, measured like the bound's rows against the sway period at the interval's
// rope (here the shorter end's). Every interval's duration grows with the transfer time in
// proportion, so one look at the fast guess gives the longest the bound allows.
GuessTiming ResolvedStretch(const Scenario& horizontal, const GuessTiming& fast, double periods,
                            const SpatialStages& spatial,
                            std::initializer_list<const TimeStages*> time_phases);

}  // namespace stsopt::transcription
