// `stsopt plan` through the library: every leg of the small bay solved at two alphas in two
// worker processes, and plan.csv's numbers against an independent Solve of a leg.
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "stsopt/bay.h"
#include "stsopt/plan.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {
namespace {

namespace fs = std::filesystem;
using testing::ReadCsv;
using testing::ReadFile;

const std::string kSmallBay = std::string(STSOPT_SOURCE_DIR) + "/tests/data/small_bay.json";

double Number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

TEST(PlanBay, PlanCsvHoldsEachLegsOwnSolution) {
  Bay bay;
  std::string error;
  ASSERT_TRUE(LoadBay(kSmallBay, &bay, &error)) << error;
  std::vector<BayLeg> legs;
  ASSERT_TRUE(PlanLegs(bay, &legs, &error)) << error;
  PlanOptions options;
  options.alphas = {0.9, 0.5};  // solved ascending
  options.jobs = 2;
  const BayPlan plan = PlanBay(bay, options, &error);
  ASSERT_EQ(plan.legs.size(), 2 * legs.size()) << error;
  EXPECT_EQ(plan.moves, 5);
  EXPECT_EQ(plan.jobs, 2);

  char pattern[] = "/tmp/stsopt_test_plan.XXXXXX";
  ASSERT_NE(mkdtemp(pattern), nullptr);
  const fs::path folder = pattern;
  ASSERT_TRUE(WritePlanResults(folder.string(), plan, &error)) << error;
  const auto rows = ReadCsv(folder / "plan.csv");
  ASSERT_EQ(rows.size(), 2 * legs.size());
  std::map<double, double> time, energy;  // per alpha, summed here from plan.csv
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const BayLeg& leg = legs[i % legs.size()];
    const double alpha = i < legs.size() ? 0.5 : 0.9;
    EXPECT_EQ(row.at("move"), std::to_string(leg.move + 1));
    EXPECT_EQ(row.at("leg"), ToString(leg.kind));
    EXPECT_EQ(row.at("box"), leg.box);
    EXPECT_EQ(Number(row.at("mass")), leg.scenario.crane.payload_mass);
    EXPECT_EQ(row.at("from"), PlaceName(leg.from));
    EXPECT_EQ(row.at("to"), PlaceName(leg.to));
    EXPECT_EQ(Number(row.at("alpha")), alpha);
    EXPECT_EQ(row.at("status"), "converged") << i;
    EXPECT_EQ(row.at("verified"), "true") << i;
    time[alpha] += Number(row.at("t_s"));
    energy[alpha] += Number(row.at("energy_kWh")) * 3.6e6;
  }
  // An independent solve of a laden and an empty leg (in this process; the plan's ran in
  // workers): plan.csv holds its own numbers, exactly.
  for (size_t i : {size_t{2}, legs.size() + 3}) {
    const BayLeg& leg = legs[i % legs.size()];
    Scenario scenario = leg.scenario;
    scenario.alpha = i < legs.size() ? 0.5 : 0.9;
    const Solution solution = Solve(scenario, SolveOptions{});
    ASSERT_TRUE(solution.summary.converged()) << solution.summary.message;
    EXPECT_TRUE(Verify(solution).verified());
    EXPECT_EQ(Number(rows[i].at("t_s")), solution.final_time) << i;
    EXPECT_EQ(Number(rows[i].at("energy_kWh")), solution.energy_total() / 3.6e6) << i;
    EXPECT_EQ(Number(rows[i].at("peak_kW")), solution.power_peaks.grid / 1000.0) << i;
    EXPECT_EQ(rows[i].at("iterations"), std::to_string(solution.summary.iterations)) << i;
  }
  // The totals: sums over the legs, 5 moves per (time / 3600 s).
  const nlohmann::json json = nlohmann::json::parse(ReadFile(folder / "plan.json"));
  ASSERT_EQ(json["totals"].size(), 2u);
  for (const nlohmann::json& totals : json["totals"]) {
    const double alpha = totals["alpha"];
    EXPECT_TRUE(totals["complete"].get<bool>());
    EXPECT_NEAR(totals["time_s"].get<double>(), time[alpha], 1e-9 * time[alpha]);
    EXPECT_NEAR(totals["energy_J"].get<double>(), energy[alpha], 1e-6 * std::abs(energy[alpha]));
    EXPECT_NEAR(totals["moves_per_hour"].get<double>(), 5 * 3600.0 / time[alpha], 1e-9);
    EXPECT_NEAR(totals["kWh_per_move"].get<double>(), energy[alpha] / 5 / 3.6e6, 1e-9);
  }
  // The faster alpha is faster, and the summary says what the slower one saves or costs.
  EXPECT_LT(time[0.9], time[0.5]);
  const std::string summary = ReadFile(folder / "summary.md");
  EXPECT_NE(summary.find("| 0.50 | "), std::string::npos) << summary;
  EXPECT_NE(summary.find("alpha 0.50 uses "), std::string::npos) << summary;
  EXPECT_NE(summary.find(" than alpha 0.90 "), std::string::npos) << summary;
  fs::remove_all(folder);
}

class PlanCli : public testing::CliTest {};

// Two moves of the small bay (3 legs) from the command line, twice into the same folder.
TEST_F(PlanCli, WritesThePlanAndReplacesItsOwnFolder) {
  nlohmann::json json = nlohmann::json::parse(ReadFile(kSmallBay));
  json["sequence"] = {{{"from", {{"row", 2}}}, {"to", {{"lane", 0}}}},
                      {{"from", {{"row", 1}}}, {"to", {{"lane", 1}}}}};
  const std::string bay = (root_ / "two_moves.json").string();
  testing::WriteFile(bay, json.dump());
  for (int run = 0; run < 2; ++run) {
    const testing::Result result = Run({"plan", bay, "--jobs", "1", "--out", Out()});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.out.find("2 moves, 3 solves"), std::string::npos) << result.out;
  }
  const auto rows = ReadCsv(fs::path(Out()) / "plan.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].at("leg"), "empty");
  EXPECT_EQ(rows[1].at("from"), "quay.lanes[0]");
  EXPECT_EQ(rows[1].at("to"), "ship.rows[1]");
  EXPECT_EQ(rows[2].at("box"), "ship.rows[1].boxes[1]");
  EXPECT_TRUE(fs::exists(fs::path(Out()) / "summary.md"));
  EXPECT_TRUE(fs::exists(fs::path(Out()) / "plan.json"));
}

}  // namespace
}  // namespace stsopt
