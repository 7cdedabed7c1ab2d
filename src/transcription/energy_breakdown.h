// What a plan's drives lose and the peaks they draw, from its NLP point: the losses
// (stsopt::EnergyLosses) integrated along its collocation polynomials, the peaks at its points.
#pragma once

#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"

namespace stsopt::transcription {

// Simpson's rule over `steps` (even) panels of each interval in its unit coordinate, with
// dt/dtau as the weight (finite at the rest points, as in the verification's quadrature).
EnergyLosses LossesOf(const CollocationProblem& problem, const double* x, int steps = 20);

// The largest powers (stsopt::PowerPeaks) at the points where the NLP's power rows are: each
// interval's ends and collocation points, with that interval's inputs. An interval end is
// thus taken with the inputs of both intervals it joins; trajectory.csv shows it once, with
// the inputs of the interval it starts, so its P_grid column can miss the peak.
// With a DC-bus store the grid's peaks are those of the net (the store's power added).
PowerPeaks PeaksOf(const CollocationProblem& problem, const double* x);

}  // namespace stsopt::transcription
