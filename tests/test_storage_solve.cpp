// Solves with a DC-bus store (drives.storage, issue 12): it never leaves [0, capacity], with a
// peak bound it lowers the grid's peak without raising the grid energy, its energy balance
// holds interval by interval and along the drive replay, and solution.json carries it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "solved_once.h"
#include "transcription/collocation_problem.h"

namespace stsopt {
namespace {

// The paper's own discretization (N 100, degree 1): its single spatial phase.
Scenario Paper() { return PaperScenario(kSpatialPhases); }

// 4 W against the free move's 5.84 W peak (the hoist lifting).
constexpr double kGridLimit = 4.0;

Scenario Bounded() {
  Scenario s = Paper();
  s.limits.grid_power = kGridLimit;
  return s;
}

DcBusStorage Store(double capacity, double efficiency, double initial_charge) {
  DcBusStorage store;
  store.capacity = capacity, store.power = 3.0, store.efficiency = efficiency;
  store.initial_charge = initial_charge;
  return store;
}

Scenario WithStore(Scenario s, const DcBusStorage& store) {
  s.drives.storage = store;
  return s;
}

const Solution& Free() { return Solved("free", Paper()); }
const Solution& BoundedAlone() { return Solved("bounded", Bounded()); }
// Lossy (0.9 each way): slowing the lift costs less than its round trip, so it is left idle.
Scenario BoundedLossyScenario() { return WithStore(Bounded(), Store(1.0, 0.81, 0.5)); }
const Solution& BoundedLossy() { return Solved("bounded lossy", BoundedLossyScenario()); }
const Solution& BoundedLossless() {
  return Solved("bounded lossless", WithStore(Bounded(), Store(1.0, 1.0, 0.5)));
}
// Too small to shave the whole peak: both of its bounds bind.
const Solution& BoundedSmall() {
  return Solved("bounded small", WithStore(Bounded(), Store(0.04, 1.0, 0.02)));
}
// A lossy store that must end fuller than it starts: 0.2 J more, 0.9 each way.
Scenario Charging() {
  DcBusStorage store = Store(1.0, 0.81, 0.1);
  store.final_charge = 0.3;
  return WithStore(Paper(), store);
}
const Solution& ChargingSolution() { return Solved("charging", Charging()); }

// The state of charge of every trajectory row within [0, capacity] (to the solver's bound
// tolerance, 1e-8 of the capacity), and the reported extremes those of the rows.
void ExpectWithinCapacity(const Solution& s) {
  const double capacity = s.scenario.drives.storage->capacity, slack = 1e-8 * capacity;
  double lowest = HUGE_VAL, highest = -HUGE_VAL;
  for (const TrajectoryPoint& p : s.trajectory) {
    EXPECT_GE(p.SOC, -slack) << "t = " << p.t;
    EXPECT_LE(p.SOC, capacity + slack) << "t = " << p.t;
    lowest = std::min(lowest, p.SOC), highest = std::max(highest, p.SOC);
  }
  EXPECT_NEAR(s.storage.lowest_charge, lowest, 1e-12);
  EXPECT_NEAR(s.storage.highest_charge, highest, 1e-12);
}

TEST(StorageSolve, WithoutAStoreThePaperIsUnchanged) {
  ASSERT_TRUE(Free().summary.converged());
  EXPECT_NEAR(Free().summary.objective, 1.4738862, 1e-7);
  EXPECT_EQ(Free().storage.energy, 0.0);
  EXPECT_EQ(PeakPowersOf(Free()).grid_without_storage, PeakPowersOf(Free()).grid);
  for (const TrajectoryPoint& p : Free().trajectory) EXPECT_EQ(p.P_storage + p.SOC, 0.0);
}

TEST(StorageSolve, ALosslessStoreUnderAPeakBoundShavesThePeakAtNoEnergy) {
  const Solution &free = Free(), &s = BoundedLossless();
  ASSERT_TRUE(s.summary.converged()) << s.summary.FullReport();
  const PowerPeaks peaks = PeakPowersOf(s), free_peaks = PeakPowersOf(free);
  EXPECT_LE(peaks.grid, kGridLimit * (1 + 1e-6));
  EXPECT_LT(peaks.grid, 0.7 * free_peaks.grid);
  // The store, not a slower move, keeps the bound: the bus still asks for the free peak.
  EXPECT_GT(peaks.grid_without_storage, 1.3 * kGridLimit);
  // Lossless and as charged at the end as at the start, it moves the energy in time only: the
  // free move is feasible with it, so neither the energy nor the time can be worse.
  EXPECT_LE(s.energy_total(), free.energy_total() * (1 + 1e-6));
  EXPECT_NEAR(s.final_time, free.final_time, 1e-5 * free.final_time);
  EXPECT_NEAR(s.summary.objective, free.summary.objective, 1e-7);
  ExpectWithinCapacity(s);
}

TEST(StorageSolve, ALossyStoreUnderAPeakBoundIsNeverWorseThanTheBoundAlone) {
  const Solution& bounded = BoundedAlone();
  const Solution& s = BoundedLossy();
  ASSERT_TRUE(bounded.summary.converged() && s.summary.converged());
  EXPECT_LE(PeakPowersOf(s).grid, kGridLimit * (1 + 1e-6));
  // Left idle the store gives the bound's own solution: the optimum can only be better.
  EXPECT_LE(s.summary.objective, bounded.summary.objective + 1e-8);
  ExpectWithinCapacity(s);
}

// The idle store's energy is not 0 and is not a rounding: it is the NLP's own q_K at a point
// inside IPOPT's relaxed bounds. IPOPT moves every bound out by bound_relax_factor (1e-8) of
// max(1, |bound|) in the scaled NLP, and stsopt keeps the point it converged to
// (honor_original_bounds no, ipopt_solver.cpp). A negative charging power draws on the store
// at eta per joule of bus energy rather than discharging's 1 / eta, so with q_K priced the
// optimum takes what the relaxed bounds of c_k, d_k and final_charge give: a few nJ out of the
// store and a round trip that "gains". With the bounds exact the same solve keeps c, d >= 0
// and s_K >= final_charge, and the model's own balance makes q_K and the loss >= 0.
TEST(StorageSolve, AnIdleStoresEnergyIsTheSolversBoundRelaxationNotARounding) {
  const Solution& relaxed = BoundedLossy();
  SolveOptions exact_bounds;
  exact_bounds.ipopt_options["bound_relax_factor"] = "0";
  const Solution exact = Solve(BoundedLossyScenario(), exact_bounds);
  for (const Solution* s : {&relaxed, &exact}) {
    ASSERT_TRUE(s->summary.converged()) << s->summary.FullReport();
    // Idle: nothing near what one use of a 1 J store would move.
    EXPECT_LT(std::fabs(s->storage.energy), 1e-7);
    EXPECT_LT(std::fabs(s->storage.final_charge - 0.5), 1e-7);
  }
  const transcription::CollocationProblem problem(relaxed.scenario);
  ASSERT_EQ(static_cast<int>(relaxed.iterate.x.size()), problem.num_variables());
  const transcription::StorageLayout& store = *problem.storage();
  const std::vector<double>& scale = problem.scaling().variables;
  const int last = store.intervals();
  auto relaxation = [&](int variable, double bound) {  // IPOPT's, back in SI
    return 1e-8 * std::max(1.0, std::fabs(bound / scale[variable])) * scale[variable];
  };
  // What is reported is q_K itself.
  EXPECT_EQ(relaxed.storage.energy, relaxed.iterate.x[store.bus_energy(last)]);
  // Below the original bounds, but never below the relaxed ones.
  double lowest_power = 0.0;
  for (int k = 0; k < last; ++k)
    for (int variable : {store.charge(k), store.discharge(k)}) {
      EXPECT_GE(relaxed.iterate.x[variable], -relaxation(variable, 0.0)) << "interval " << k;
      lowest_power = std::min(lowest_power, relaxed.iterate.x[variable]);
    }
  EXPECT_LT(lowest_power, 0.0);
  EXPECT_GE(relaxed.storage.final_charge, 0.5 - relaxation(store.charge_state(last), 0.5));
  EXPECT_LT(relaxed.storage.energy, 0.0);
  EXPECT_LT(relaxed.storage.Loss(), 0.0);
  // Exact bounds: a lossy round trip from non-negative powers, as the model says.
  for (int k = 0; k < last; ++k) {
    EXPECT_GE(exact.iterate.x[store.charge(k)], 0.0) << "interval " << k;
    EXPECT_GE(exact.iterate.x[store.discharge(k)], 0.0) << "interval " << k;
  }
  EXPECT_GE(exact.storage.final_charge, 0.5);
  EXPECT_GE(exact.storage.energy, 0.0);
  EXPECT_GE(exact.storage.Loss(), 0.0);
}

TEST(StorageSolve, TheChargeNeverLeavesZeroToCapacityWhenTheCapacityBinds) {
  const Solution& s = BoundedSmall();
  ASSERT_TRUE(s.summary.converged()) << s.summary.FullReport();
  ExpectWithinCapacity(s);
  const double capacity = s.scenario.drives.storage->capacity;
  // It is used to its limits: emptied or filled (at a bound, to the solver's tolerance).
  EXPECT_TRUE(s.storage.lowest_charge < 1e-6 * capacity ||
              s.storage.highest_charge > (1 - 1e-6) * capacity)
      << std::setprecision(12) << s.storage.lowest_charge << " .. " << s.storage.highest_charge;
  EXPECT_LE(PeakPowersOf(s).grid, kGridLimit * (1 + 1e-6));
  // Too small to replace a slower move entirely, but it helps.
  EXPECT_LE(s.summary.objective, BoundedAlone().summary.objective + 1e-8);
}

TEST(StorageSolve, TheEnergyBalanceHoldsIntervalByInterval) {
  const Solution& s = ChargingSolution();
  ASSERT_TRUE(s.summary.converged()) << s.summary.FullReport();
  const double eta = 0.9;  // sqrt(0.81) each way
  // From the trajectory's interval ends: the charge follows the bus power with the one-way
  // efficiency (never charging and discharging at once, which would only lose energy).
  std::vector<const TrajectoryPoint*> ends;
  for (const TrajectoryPoint& p : s.trajectory)
    if (p.is_interval_end) ends.push_back(&p);
  double bus = 0.0, worst = 0.0;
  for (size_t i = 0; i + 1 < ends.size(); ++i) {
    const TrajectoryPoint &a = *ends[i], &b = *ends[i + 1];
    const double dt = b.t - a.t, power = a.P_storage;
    const double expected = power >= 0 ? eta * power * dt : power * dt / eta;
    worst = std::max(worst, std::fabs(b.SOC - a.SOC - expected));
    bus += power * dt;
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(bus, s.storage.energy, 1e-9);
  // At least what the store must gain, paid through the charging efficiency.
  EXPECT_GE(s.storage.final_charge, 0.3 * (1 - 1e-8));
  EXPECT_GE(s.storage.energy, (s.storage.final_charge - 0.1) / eta - 1e-7)
      << std::setprecision(12) << s.storage.energy << " " << s.storage.final_charge;
  EXPECT_NEAR(s.storage.Loss(), s.storage.energy - (s.storage.final_charge - 0.1), 1e-15);
  EXPECT_GT(s.storage.Loss(), 0.0);
  // The grid pays the bus demand and the store.
  EXPECT_NEAR(s.energy_total(), s.energy_trolley + s.energy_hoist + s.storage.energy, 1e-15);
  ExpectWithinCapacity(s);
}

TEST(StorageSolve, TheDriveReplayCountsTheStoreAndKeepsItsCharge) {
  const Solution& s = ChargingSolution();
  ASSERT_TRUE(s.summary.converged());
  const Verification v = Verify(s);
  const ReplayMeasures& m = v.drive.measures;
  ASSERT_TRUE(m.replayed) << v.drive.failure;
  ASSERT_TRUE(m.has_storage);
  // The store keeps its schedule in time, so the replay's store is the plan's.
  EXPECT_NEAR(m.storage_energy, s.storage.energy, 1e-6 * s.storage.energy);
  EXPECT_GE(m.lowest_charge, -1e-8);
  EXPECT_LE(m.highest_charge, 1.0 + 1e-8);
  // The replay's grid energy counts the store, so it bears out the plan's (> 0.22 J of store
  // against 0.19 J of drives: without it the gap would be over half the energy).
  EXPECT_NEAR(m.energy, s.energy_total(), 0.05 * s.energy_total());
  EXPECT_NEAR(v.polynomial_energy, s.energy_total(), 0.01 * s.energy_total());
}

TEST(StorageSolve, SolutionJsonCarriesTheStoreAndReadsBack) {
  const Solution& s = ChargingSolution();
  ASSERT_TRUE(s.summary.converged());
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("stsopt_storage_solve_" + std::to_string(getpid()));
  std::string error;
  ASSERT_TRUE(WriteSolution(folder.string(), s, &error)) << error;
  std::ifstream in(folder / "solution.json");
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json.at("energy").at("storage").get<double>(), s.storage.energy);
  EXPECT_EQ(json.at("energy").at("total").get<double>(), s.energy_total());
  const nlohmann::json& store = json.at("storage");
  EXPECT_EQ(store.at("final_charge").get<double>(), s.storage.final_charge);
  EXPECT_EQ(store.at("without_storage").at("energy").get<double>(), s.EnergyWithoutStorage());
  EXPECT_EQ(store.at("without_storage").at("peak_power").get<double>(),
            PeakPowersOf(s).grid_without_storage);
  Solution read;
  ASSERT_TRUE(ReadSolution(folder.string(), &read, &error)) << error;
  EXPECT_EQ(read.storage.energy, s.storage.energy);
  EXPECT_EQ(read.storage.final_charge, s.storage.final_charge);
  ASSERT_EQ(read.trajectory.size(), s.trajectory.size());
  EXPECT_EQ(read.trajectory.back().SOC, s.trajectory.back().SOC);
  // The report says what the grid would have seen without the store.
  const std::string report = ResultReport(s);
  EXPECT_NE(report.find("without it"), std::string::npos) << report;
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace stsopt
