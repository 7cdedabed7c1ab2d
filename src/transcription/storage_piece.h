// The DC-bus store (drives.storage, storage_rows.h) as a piece of the move: c and d per move
// interval and s and q per interval end (StorageLayout), two integration rows per interval, its
// net power c_k - d_k in the grid power and its bus energy q_K in the energy cost. Its chain of
// charges runs through every stage, so the problem then declares no stage structure.
#pragma once

#include <memory>
#include <vector>

#include "transcription/move_piece.h"
#include "transcription/storage_rows.h"

namespace stsopt::transcription {

class StoragePiece final : public MovePiece {
 public:
  StoragePiece(const DcBusStorage& storage, int begin, int move_intervals)
      : MovePiece(begin), storage_(storage), layout_(begin, move_intervals) {}
  const StorageLayout& layout() const { return layout_; }

  int end() const override { return layout_.end(); }
  // Powers in [0, power], charges in [0, capacity], s_0 and q_0 fixed, s_K >= final_charge.
  void SetBounds(std::vector<double>* lower, std::vector<double>* upper) const override;
  // Idle: no power, the initial charge throughout.
  void SetGuess(const MoveGuess& move, std::vector<double>* x) const override;
  // Powers by the grid's scale, charges and bus energies by the energy scale.
  void SetScales(const CharacteristicScales& units, std::vector<double>* scales) const override;
  // What the grid put into the store is grid energy too.
  void AddObjectiveGradient(double energy_weight, std::vector<double>* gradient) const override;
  // None: q_K is 0 at the idle guess, and the floor is the drives' energy's.
  double ObjectiveScaleShare(const std::vector<double>&, const std::vector<double>&, double,
                             const CharacteristicScales&) const override {
    return 0.0;
  }
  // StorageRows.
  std::vector<std::unique_ptr<RowFamily>> PointFamilies(const Scenario& scenario,
                                                        const PhaseStages& phase,
                                                        const CharacteristicScales& units,
                                                        int first_interval) const override;
  // c_k - d_k, constant over the interval.
  LinearCombination GridPowerTerm(int move_interval, double) const override {
    return layout_.NetPower(move_interval);
  }
  LinearCombination GridPowerCeiling() const override { return {}; }
  bool CouplesStages() const override { return true; }

 private:
  DcBusStorage storage_;
  StorageLayout layout_;
};

}  // namespace stsopt::transcription
