// The DC-bus store (drives.storage) in the NLP, a piece of its own beside the phases
// (storage_piece.h). Over each interval k of the move (all phases in time order) the store
// charges at c_k and discharges at d_k, both measured at the bus, held constant over the
// interval and in [0, power]. At every interval end j it holds the state of charge s_j, in
// [0, capacity], and q_j, the bus energy put into the store so far (charged less discharged).
// Both are integrated like the Mayer energies, exactly for the piecewise-constant powers:
//   s_{k+1} = s_k + (eta c_k - d_k / eta) (t_{k+1} - t_k),  eta = sqrt(efficiency),
//   q_{k+1} = q_k + (c_k - d_k) (t_{k+1} - t_k),
// with s_0 = initial_charge, s_K >= final_charge (at least) and q_0 = 0. The grid sees the net,
// P_grid = z_T + z_H + auxiliary_power + c_k - d_k (GridPowerRows), and the energy cost counts
// q_K with the drives' energies, so the store is used where it pays: to shave a peak that
// limits.grid_power or objective.peak_weight prices, or to meet final_charge.
#pragma once

#include <memory>
#include <vector>

#include "stsopt/scenario.h"
#include "transcription/characteristic_scales.h"
#include "transcription/phase_stages.h"

namespace stsopt::transcription {

// Where the store's variables are: c and d per interval, then s and q per interval end.
class StorageLayout {
 public:
  StorageLayout(int begin, int intervals) : begin_(begin), intervals_(intervals) {}
  int begin() const { return begin_; }
  int end() const { return begin_ + 4 * intervals_ + 2; }
  int intervals() const { return intervals_; }
  int charge(int interval) const { return begin_ + 2 * interval; }
  int discharge(int interval) const { return begin_ + 2 * interval + 1; }
  int charge_state(int end_point) const { return begin_ + 2 * intervals_ + end_point; }
  int bus_energy(int end_point) const { return begin_ + 3 * intervals_ + 1 + end_point; }
  // c_k - d_k: what the store draws from the bus over move interval k.
  LinearCombination NetPower(int interval) const {
    return {{charge(interval), 1.0}, {discharge(interval), -1.0}};
  }

 private:
  int begin_, intervals_;
};

// The share of the round trip lost each way.
double OneWayEfficiency(const DcBusStorage& storage);

// The two integration rows of each interval of one phase, whose interval 0 is the move's
// interval `first_interval`; added once per interval (at its start).
class StorageRows final : public PhaseRowFamily {
 public:
  StorageRows(const Scenario& scenario, const PhaseStages& stages,
              const CharacteristicScales& units, const StorageLayout& layout, int first_interval);
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  const StorageLayout& layout_;
  int first_interval_;
  double eta_;
  std::unique_ptr<PointFunction> step_;
};

}  // namespace stsopt::transcription
