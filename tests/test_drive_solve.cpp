// Solves with the drive model (issue 12): the neutral drives block leaves the paper unchanged,
// the auxiliaries cost exactly P t_f, the energy balance holds along the drive replay of a lossy
// plan, a grid power limit binds where it should and the peak penalty lowers the peak.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/crane_model.h"
#include "model/drive_losses.h"
#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "solved_once.h"
#include "verify/simpson.h"
#include "lossy_drives.h"

namespace stsopt {
namespace {

// The paper's drives, every loss on, and 0.05 W of auxiliaries.
Scenario Lossy() {
  return WithLossyDrives(PaperScenario(kSpatialPhases), 0.9, 3e-3, {0.03, 0.1, 0.02}, 0.2, 0.05);
}

double PeakGridPower(const Solution& solution) { return PeakPowersOf(solution).grid; }

// The largest P_grid of the trajectory's rows, each interval end once.
double PeakOfTheRows(const Solution& solution) {
  double peak = -HUGE_VAL;
  for (const TrajectoryPoint& p : solution.trajectory) peak = std::max(peak, p.P_grid);
  return peak;
}

const Solution& LossySolution() { return Solved("lossy", Lossy()); }

TEST(DriveSolve, TheNeutralDrivesBlockLeavesThePaperUnchanged) {
  // The long form of the paper's drives, as a file gives it: efficiencies 1 and 0.8, no loss.
  Scenario neutral;
  std::string error;
  std::string json = ScenarioToJson(PaperScenario(kSpatialPhases));
  const std::string drives_block =
      R"("drives": {"speed_loop_bandwidth": 5, "auxiliary_power": 0,)"
      R"( "trolley": {"motoring_efficiency": 1, "regeneration_efficiency": 0.8,)"
      R"( "copper_loss": 0, "friction": {"coulomb": 0, "viscous": 0}, "inertia": 0},)"
      R"( "hoist": {"motoring_efficiency": 1, "regeneration_efficiency": 0.8,)"
      R"( "copper_loss": 0, "friction": {"coulomb": 0, "viscous": 0}, "inertia": 0}})";
  const size_t drives = json.find("\"drives\"");
  const size_t end = json.find('}', drives);
  ASSERT_NE(drives, std::string::npos);
  json.replace(drives, end + 1 - drives, drives_block);
  // The short form must go: giving both is an error.
  const size_t regeneration = json.find("\"regeneration\"");
  json.erase(regeneration, json.find('}', regeneration) + 2 - regeneration);
  ASSERT_TRUE(ParseScenario(json, &neutral, &error)) << error << "\n" << json;
  const Solution& paper = Solved("paper", PaperScenario(kSpatialPhases));
  const Solution& with_block = Solved("neutral", neutral);
  ASSERT_TRUE(paper.summary.converged());
  ASSERT_TRUE(with_block.summary.converged());
  EXPECT_NEAR(paper.summary.objective, 1.4738862, 1e-6);
  EXPECT_NEAR(with_block.summary.objective, paper.summary.objective, 1e-9);
  EXPECT_NEAR(with_block.final_time, paper.final_time, 1e-9);
  EXPECT_NEAR(with_block.energy_total(), paper.energy_total(), 1e-9);
  EXPECT_EQ(with_block.energy_auxiliary, 0.0);
  EXPECT_EQ(with_block.losses.copper + with_block.losses.friction, 0.0);
  EXPECT_NEAR(PeakGridPower(with_block), PeakGridPower(paper), 1e-9);
  EXPECT_NEAR(PeakOfTheRows(with_block), PeakOfTheRows(paper), 1e-9);
}

TEST(DriveSolve, TheAuxiliariesCostTheirPowerTimesTheMoveTimeExactly) {
  const Solution& s = LossySolution();
  ASSERT_TRUE(s.summary.converged()) << s.summary.FullReport();
  EXPECT_EQ(s.energy_auxiliary, 0.05 * s.final_time);
  EXPECT_EQ(s.energy_total(), s.energy_trolley + s.energy_hoist + s.energy_auxiliary);
  // The objective counts the grid's whole energy.
  EXPECT_NEAR(s.summary.objective, 0.5 * s.final_time + 0.5 * s.energy_total(), 1e-8);
  // Every loss is there and takes energy.
  EXPECT_GT(s.losses.copper, 0.0);
  EXPECT_GT(s.losses.friction, 0.0);
  EXPECT_GT(s.losses.conversion, 0.0);
  // The losses cost: more energy than the paper's drives for the same move.
  EXPECT_GT(s.summary.objective, Solved("paper", PaperScenario(kSpatialPhases)).summary.objective);
}

// The time-model state and inputs of a replay sample, into the power balance.
model::PowerBalance BalanceAt(const Scenario& s, const ReplaySample& q) {
  const double* x = q.state;
  return model::PowerBalanceAt(s, x[model::kSpeed], x[model::kRope], x[model::kRopeRate],
                               x[model::kSway], x[model::kSwayRate], q.force[0], q.force[1]);
}

TEST(DriveSolve, TheEnergyBalanceHoldsAlongTheDriveReplayOfALossyPlan) {
  const Solution& s = LossySolution();
  ASSERT_TRUE(s.summary.converged());
  Replay replay;
  const Verification v = Verify(s, VerifyOptions{}, &replay);
  ASSERT_TRUE(replay.completed) << replay.failure;
  // Each part on its own, Simpson over each interval's uniform samples.
  double grid = 0, copper = 0, friction = 0, conversion = 0, auxiliary = 0;
  std::vector<double> parts[5];
  double from = 0.0, to = 0.0;
  int current = 0;
  auto close = [&] {
    if (parts[0].size() < 2) return;
    const double h = (to - from) / (parts[0].size() - 1);
    double* sums[5] = {&grid, &copper, &friction, &conversion, &auxiliary};
    for (int i = 0; i < 5; ++i) *sums[i] += Simpson(parts[i], h), parts[i].clear();
  };
  for (const ReplaySample& q : replay.samples) {
    if (!q.on_uniform_grid) continue;
    if (q.interval != current) close(), current = q.interval;
    if (parts[0].empty()) from = q.t;
    to = q.t;
    const model::PowerBalance b = BalanceAt(s.scenario, q);
    const double values[5] = {b.grid, b.copper, b.friction, b.conversion, b.auxiliary};
    for (int i = 0; i < 5; ++i) parts[i].push_back(values[i]);
  }
  close();
  auto stored = [&](const double* x) {
    return model::MechanicalEnergy(s.scenario.crane, x) +
           model::DriveKineticEnergy(s.scenario, x[model::kSpeed], x[model::kRope],
                                     x[model::kRopeRate], x[model::kSway], x[model::kSwayRate]);
  };
  const double motion = stored(replay.samples.back().state) - stored(replay.samples.front().state);
  EXPECT_NEAR(auxiliary, 0.05 * replay.samples.back().t, 1e-12);
  EXPECT_NEAR(grid, motion + copper + friction + conversion + auxiliary, 1e-6 * std::fabs(grid))
      << "grid " << grid << ", motion " << motion;
  // The verification's own replay energy is the same grid energy.
  EXPECT_NEAR(v.drive.measures.energy, grid, 1e-9 * std::fabs(grid));
  // And the plan's losses are the replay's, to the plan's accuracy (the drive replay follows it).
  EXPECT_NEAR(s.losses.copper, copper, 0.02 * copper);
  EXPECT_NEAR(s.losses.friction, friction, 0.05 * friction);
}

TEST(DriveSolve, SolutionJsonHoldsTheEnergyBreakdownAndReadsBack) {
  const Solution& s = LossySolution();
  ASSERT_TRUE(s.summary.converged());
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("stsopt_drive_solve_" + std::to_string(getpid()));
  std::string error;
  ASSERT_TRUE(WriteSolution(folder.string(), s, &error)) << error;
  std::ifstream in(folder / "solution.json");
  const nlohmann::json energy = nlohmann::json::parse(in).at("energy");
  EXPECT_EQ(energy.at("auxiliary").get<double>(), s.energy_auxiliary);
  EXPECT_EQ(energy.at("total").get<double>(), s.energy_total());
  EXPECT_EQ(energy.at("losses").at("copper").get<double>(), s.losses.copper);
  EXPECT_EQ(energy.at("losses").at("friction").get<double>(), s.losses.friction);
  EXPECT_EQ(energy.at("storage").get<double>(), 0.0);
  EXPECT_EQ(energy.at("peak_power").at("grid").get<double>(), PeakPowersOf(s).grid);
  EXPECT_EQ(energy.at("peak_power").at("hoist").get<double>(), PeakPowersOf(s).hoist_grid);
  Solution read;
  ASSERT_TRUE(ReadSolution(folder.string(), &read, &error)) << error;
  EXPECT_EQ(read.energy_auxiliary, s.energy_auxiliary);
  EXPECT_EQ(read.losses.copper, s.losses.copper);  // recomputed from the NLP point
  EXPECT_EQ(PeakPowersOf(read).grid, PeakPowersOf(s).grid);
  std::filesystem::remove_all(folder);
}

TEST(DriveSolve, AGridPowerLimitBindsAtItsValueAndNoFurther) {
  const Solution& free = LossySolution();
  ASSERT_TRUE(free.summary.converged());
  const double unconstrained = PeakGridPower(free);
  Scenario limited = Lossy();
  limited.limits.grid_power = 0.7 * unconstrained;
  const Solution& s = Solved("grid limited", limited);
  ASSERT_TRUE(s.summary.converged()) << s.summary.FullReport();
  const double limit = *limited.limits.grid_power, peak = PeakGridPower(s);
  // Active: reached to the epigraph's slack (z >= P_grid at the rows' points, z linear).
  EXPECT_LE(peak, limit * (1 + 1e-6));
  EXPECT_GE(peak, 0.97 * limit) << "the limit is active";
  EXPECT_LE(PeakOfTheRows(s), peak);
  EXPECT_GT(s.summary.objective, free.summary.objective);
}

TEST(DriveSolve, APeakWeightLowersThePeak) {
  const Solution& free = LossySolution();
  Scenario weighted = Lossy();
  weighted.objective.peak_weight = 0.1;  // [s]: 1 W of peak costs as much as 0.1 J
  const Solution& s = Solved("peak weighted", weighted);
  ASSERT_TRUE(s.summary.converged()) << s.summary.FullReport();
  const double peak = PeakGridPower(s), free_peak = PeakGridPower(free);
  EXPECT_LT(peak, 0.95 * free_peak);
  // Paid for with time or energy.
  EXPECT_GT(0.5 * s.final_time + 0.5 * s.energy_total(),
            0.5 * free.final_time + 0.5 * free.energy_total());
  // The objective holds the peak's energy equivalent: the NLP's peak variable p is above
  // P_grid at every row point, by at most the epigraph's slack (z linear, z >= P_grid).
  const double with_peak = 0.5 * s.final_time + 0.5 * (s.energy_total() + 0.1 * peak);
  EXPECT_GE(s.summary.objective, with_peak - 1e-7 * with_peak);  // to the solver tolerance
  EXPECT_LE(s.summary.objective, with_peak + 0.5 * 0.1 * 0.03 * peak);
}

}  // namespace
}  // namespace stsopt
