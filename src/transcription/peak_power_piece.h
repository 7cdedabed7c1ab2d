// The peak grid power (objective.peak_weight > 0) as one variable p of the NLP: the grid power
// rows hold p at or above the grid power at their points, and the energy cost prices it,
// peak_weight p, so that the solver lowers the move's peak. Every stage's grid power rows share
// p, so the problem then declares no stage structure.
#pragma once

#include <memory>
#include <vector>

#include "transcription/move_piece.h"

namespace stsopt::transcription {

class PeakPowerPiece final : public MovePiece {
 public:
  PeakPowerPiece(int variable, double peak_weight) : MovePiece(variable), weight_(peak_weight) {}
  int variable() const { return begin(); }

  int end() const override { return begin() + 1; }
  // Free: the rows bound it from below.
  void SetBounds(std::vector<double>*, std::vector<double>*) const override {}
  // The largest grid power at the move's interval ends (where a z of degree <= 1 peaks).
  void SetGuess(const MoveGuess& move, std::vector<double>* x) const override;
  void SetScales(const CharacteristicScales& units, std::vector<double>* scales) const override;
  void AddObjectiveGradient(double energy_weight, std::vector<double>* gradient) const override;
  // Kept from vanishing by the floor's power, energy_floor over the time scale.
  double ObjectiveScaleShare(const std::vector<double>& gradient, const std::vector<double>& x,
                             double energy_floor,
                             const CharacteristicScales& units) const override;
  // Its rows are the grid power rows' own (GridPowerCeiling).
  std::vector<std::unique_ptr<RowFamily>> PointFamilies(const Scenario&, const PhaseStages&,
                                                        const CharacteristicScales&,
                                                        int) const override {
    return {};
  }
  LinearCombination GridPowerTerm(int, double) const override { return {}; }
  LinearCombination GridPowerCeiling() const override { return {{variable(), 1.0}}; }
  bool CouplesStages() const override { return true; }

 private:
  double weight_;
};

}  // namespace stsopt::transcription
