// Where a solution's grid energy goes, part by part (report/energy_shares.h): the parts of the
// stacked-bar figure and the summaries add up to what the grid delivers, each loss is its own
// number, and a part too small to see joins the motion.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "report/energy_shares.h"
#include "stsopt/solve.h"

namespace stsopt {
namespace {

std::map<std::string, double> Parts(const Solution& s) {
  std::map<std::string, double> parts;
  for (const report::EnergyShare& share : report::EnergySharesOf(s)) {
    EXPECT_EQ(parts.count(share.name), 0u) << share.name;
    parts[share.name] = share.energy;
  }
  return parts;
}

double Sum(const std::map<std::string, double>& parts) {
  double sum = 0.0;
  for (const auto& [name, energy] : parts) sum += energy;
  return sum;
}

// A lossy move that lowers its payload (the motion gives energy back) into a store.
Solution LossyWithStore() {
  Solution s;
  s.energy_trolley = 0.3, s.energy_hoist = -1.1, s.energy_auxiliary = 0.4;
  s.losses = {0.25, 0.05, 0.35};
  DcBusStorage store;
  store.capacity = 1.0, store.power = 1.0, store.initial_charge = 0.2;
  s.scenario.drives.storage = store;
  s.storage.energy = 0.3, s.storage.initial_charge = 0.2, s.storage.final_charge = 0.45;
  return s;
}

TEST(EnergyShares, AddUpToWhatTheGridDeliversWithEveryLossOnItsOwn) {
  const Solution s = LossyWithStore();
  const std::map<std::string, double> parts = Parts(s);
  EXPECT_NEAR(Sum(parts), s.energy_total(), 1e-15);
  EXPECT_EQ(parts.at("auxiliaries"), 0.4);
  EXPECT_EQ(parts.at("copper"), 0.25);
  EXPECT_EQ(parts.at("friction"), 0.05);
  EXPECT_EQ(parts.at("conversion"), 0.35);
  EXPECT_NEAR(parts.at("storage loss"), 0.05, 1e-15);       // 0.3 in, 0.25 kept
  EXPECT_NEAR(parts.at("left in the store"), 0.25, 1e-15);
  // total 0.3 - 1.1 + 0.4 + 0.3 = -0.1; the motion is what is left: -0.1 - 1.35 = -1.45.
  EXPECT_NEAR(parts.at("motion"), -1.45, 1e-15);
}

TEST(EnergyShares, ThePapersDrivesHaveTheConversionAndTheMotionAlone) {
  Solution s;
  s.energy_trolley = 0.075, s.energy_hoist = 0.12;
  s.losses.conversion = 0.194;
  const std::map<std::string, double> parts = Parts(s);
  EXPECT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts.at("conversion"), 0.194);
  EXPECT_NEAR(parts.at("motion"), 0.001, 1e-15);
  EXPECT_NEAR(Sum(parts), s.energy_total(), 1e-15);
}

TEST(EnergyShares, AStoreIdleToTheSolversToleranceJoinsTheMotion) {
  Solution s;
  s.energy_trolley = 0.1, s.energy_hoist = 0.1, s.losses.conversion = 0.19;
  s.scenario.drives.storage = DcBusStorage{1.0, 1.0, 0.9, 0.5, {}};
  s.storage = {-4e-9, 0.5, 0.5 - 5e-9, 0.5 - 5e-9, 0.5};
  const std::map<std::string, double> parts = Parts(s);
  EXPECT_EQ(parts.count("storage loss"), 0u);
  EXPECT_EQ(parts.count("left in the store"), 0u);
  EXPECT_NEAR(Sum(parts), s.energy_total(), 1e-15);
}

}  // namespace
}  // namespace stsopt
