#include "report/energy_shares.h"

#include <algorithm>
#include <cmath>

namespace stsopt::report {

std::vector<EnergyShare> EnergySharesOf(const Solution& s) {
  const StorageOutcome& store = s.storage;
  const std::vector<EnergyShare> parts = {
      {"auxiliaries", s.energy_auxiliary},
      {"copper", s.losses.copper},
      {"friction", s.losses.friction},
      {"conversion", s.losses.conversion},
      {"storage loss", store.Loss()},
      {"left in the store", store.final_charge - store.initial_charge}};
  // A part too small to see (a store left idle to the solver's tolerance) joins the motion.
  double largest = std::fabs(s.energy_total());
  for (const EnergyShare& part : parts) largest = std::max(largest, std::fabs(part.energy));
  std::vector<EnergyShare> shares;
  double accounted = 0.0;
  for (const EnergyShare& part : parts) {
    if (!(std::fabs(part.energy) > kVisibleShare * largest)) continue;
    accounted += part.energy;
    shares.push_back(part);
  }
  shares.push_back({"motion", s.energy_total() - accounted});
  return shares;
}

}  // namespace stsopt::report
