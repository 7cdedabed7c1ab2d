#include "transcription/spatial_phase_guess.h"

namespace stsopt::transcription {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;

void SetSpatialGuess(const SpatialStages& stages, const InitialGuess& guess,
                     std::vector<double>* point) {
  const VariableLayout& layout = stages.layout();
  const std::vector<double>& grid = stages.grid();
  const LagrangeBasis& aux_basis = stages.aux_basis();
  std::vector<double>& x = *point;
  for (int k = 0; k < layout.intervals(); ++k) {
    const double h = grid[k + 1] - grid[k];
    for (int r = (k == 0 ? 0 : 1); r < stages.state_basis().size(); ++r) {
      const GuessPoint g = guess.At(stages.NodePosition(k, r));
      for (int i = 0; i < kNumSpatialStates; ++i) x[layout.state(layout.node(k, r), i)] = g.state[i];
    }
    // Inputs and z from the interval's middle; z's nodes get their own values.
    const GuessPoint middle = guess.At(grid[k] + 0.5 * h);
    for (int i = 0; i < kNumInputs; ++i) x[layout.input(k, i)] = middle.input[i];
    for (int m = 0; m < aux_basis.size(); ++m) {
      const GuessPoint g = guess.At(grid[k] + h * aux_basis.nodes()[m]);
      for (int d = 0; d < kNumDrives; ++d) x[layout.aux(k, d, m)] = g.aux[d];
    }
  }
}

}  // namespace stsopt::transcription
