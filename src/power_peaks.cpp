#include "stsopt/solve.h"

namespace stsopt {

// Computed from the NLP point (transcription::PeaksOf): trajectory.csv shows each interval end
// once, so its rows alone can miss the peak.
PowerPeaks PeakPowersOf(const Solution& solution) { return solution.power_peaks; }

}  // namespace stsopt
