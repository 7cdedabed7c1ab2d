#include "transcription/guess_stretch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/crane_model.h"

namespace stsopt::transcription {

GuessTiming ResolvedStretch(const Scenario& horizontal, const GuessTiming& fast, double periods,
                            const SpatialStages& spatial,
                            std::initializer_list<const TimeStages*> time_phases) {
  const InitialGuess probe(horizontal, fast);
  const double g = horizontal.crane.gravity;
  double worst = 0.0;  // the fast guess's longest interval, in sway periods
  auto interval = [&](double from, double to, int intervals) {
    const GuessPoint a = probe.At(from), b = probe.At(to);
    const double rope = std::min(a.state[model::kSpatialRope], b.state[model::kSpatialRope]);
    const double duration = (b.state[model::kTime] - a.state[model::kTime]) / intervals;
    worst = std::max(worst, duration / (2.0 * M_PI * std::sqrt(rope / g)));
  };
  const std::vector<double>& grid = spatial.grid();
  for (size_t k = 0; k + 1 < grid.size(); ++k) interval(grid[k], grid[k + 1], 1);
  for (const TimeStages* phase : time_phases)
    if (phase != nullptr)
      interval(phase->window().from, phase->window().to, phase->layout().intervals());
  GuessTiming stretched = fast;
  const double longest = worst > 0.0 ? fast.transfer_time * periods / worst : fast.transfer_time;
  stretched.transfer_time = std::clamp(ObjectiveTransferTime(horizontal, fast),
                                       fast.transfer_time,
                                       std::max(fast.transfer_time, longest));
  return stretched;
}

}  // namespace stsopt::transcription
