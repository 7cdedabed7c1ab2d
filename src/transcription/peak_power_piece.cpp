#include "transcription/peak_power_piece.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stsopt::transcription {

void PeakPowerPiece::SetGuess(const MoveGuess& move, std::vector<double>* x) const {
  double peak = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < move.intervals; ++k)
    for (double tau : {0.0, 1.0}) peak = std::max(peak, move.grid_power(k, tau));
  (*x)[variable()] = peak;
}

void PeakPowerPiece::SetScales(const CharacteristicScales& units,
                               std::vector<double>* scales) const {
  (*scales)[variable()] = units.GridPower();
}

void PeakPowerPiece::AddObjectiveGradient(double energy_weight,
                                          std::vector<double>* gradient) const {
  (*gradient)[variable()] = energy_weight * weight_;
}

double PeakPowerPiece::ObjectiveScaleShare(const std::vector<double>& gradient,
                                           const std::vector<double>& x, double energy_floor,
                                           const CharacteristicScales& units) const {
  return gradient[variable()] * std::max(std::fabs(x[variable()]), energy_floor / units.time);
}

}  // namespace stsopt::transcription
