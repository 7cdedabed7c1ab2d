#include "transcription/storage_piece.h"

namespace stsopt::transcription {

void StoragePiece::SetBounds(std::vector<double>* lower, std::vector<double>* upper) const {
  for (int k = 0; k < layout_.intervals(); ++k) {
    for (int variable : {layout_.charge(k), layout_.discharge(k)})
      (*lower)[variable] = 0.0, (*upper)[variable] = storage_.power;
  }
  for (int j = 0; j <= layout_.intervals(); ++j)
    (*lower)[layout_.charge_state(j)] = 0.0, (*upper)[layout_.charge_state(j)] = storage_.capacity;
  (*lower)[layout_.charge_state(0)] = (*upper)[layout_.charge_state(0)] = storage_.initial_charge;
  (*lower)[layout_.charge_state(layout_.intervals())] = storage_.RequiredFinalCharge();
  (*lower)[layout_.bus_energy(0)] = (*upper)[layout_.bus_energy(0)] = 0.0;
}

void StoragePiece::SetGuess(const MoveGuess&, std::vector<double>* x) const {
  for (int k = 0; k < layout_.intervals(); ++k)
    (*x)[layout_.charge(k)] = (*x)[layout_.discharge(k)] = 0.0;
  for (int j = 0; j <= layout_.intervals(); ++j) {
    (*x)[layout_.charge_state(j)] = storage_.initial_charge;
    (*x)[layout_.bus_energy(j)] = 0.0;
  }
}

void StoragePiece::SetScales(const CharacteristicScales& units,
                             std::vector<double>* scales) const {
  for (int k = 0; k < layout_.intervals(); ++k)
    (*scales)[layout_.charge(k)] = (*scales)[layout_.discharge(k)] = units.GridPower();
  for (int j = 0; j <= layout_.intervals(); ++j)
    (*scales)[layout_.charge_state(j)] = (*scales)[layout_.bus_energy(j)] = units.energy;
}

void StoragePiece::AddObjectiveGradient(double energy_weight,
                                        std::vector<double>* gradient) const {
  (*gradient)[layout_.bus_energy(layout_.intervals())] = energy_weight;
}

std::vector<std::unique_ptr<RowFamily>> StoragePiece::PointFamilies(
    const Scenario& scenario, const PhaseStages& phase, const CharacteristicScales& units,
    int first_interval) const {
  std::vector<std::unique_ptr<RowFamily>> made;
  made.push_back(std::make_unique<StorageRows>(scenario, phase, units, layout_, first_interval));
  return made;
}

}  // namespace stsopt::transcription
