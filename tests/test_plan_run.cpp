// `stsopt plan` through the library: every leg of the small bay solved at two alphas in two
// worker processes, and plan.csv's numbers against an independent Solve of a leg.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "stsopt/bay.h"
#include "stsopt/pareto.h"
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

// The bay's time and energy at each alpha, summed here from the plan's legs.
struct LegSums {
  double time = 0.0, energy = 0.0;
  int legs = 0, converged = 0;
};
std::map<double, LegSums> SumLegs(const BayPlan& plan) {
  std::map<double, LegSums> sums;
  for (const LegResult& leg : plan.legs) {
    LegSums& s = sums[leg.alpha];
    ++s.legs;
    if (!leg.converged()) continue;
    ++s.converged;
    s.time += leg.time;
    s.energy += leg.energy;
  }
  return sums;
}

// Between 0.5 (127.7 moves per hour) and 0.9 (130.8): the search bisects, and its choice meets
// the rate with the least energy of every alpha it tried that does.
TEST(PlanBay, TargetRateMeetsItWithTheLeastEnergyTried) {
  Bay bay;
  std::string error;
  ASSERT_TRUE(LoadBay(kSmallBay, &bay, &error)) << error;
  PlanOptions options;
  options.alphas = {0.5, 0.9};
  options.jobs = 2;
  const double target = 129.0;
  options.target_moves_per_hour = target;
  const BayPlan plan = PlanBay(bay, options, &error);
  ASSERT_FALSE(plan.legs.empty()) << error;
  ASSERT_TRUE(plan.target.has_value());
  const TargetChoice& choice = *plan.target;
  const std::map<double, LegSums> sums = SumLegs(plan);
  ASSERT_EQ(sums.size(), plan.alphas.size());
  // The given alphas bracket the target (else the search has nothing to do)...
  ASSERT_EQ(sums.at(0.5).converged, sums.at(0.5).legs);
  ASSERT_EQ(sums.at(0.9).converged, sums.at(0.9).legs);
  ASSERT_LT(plan.moves * 3600.0 / sums.at(0.5).time, target);
  ASSERT_GE(plan.moves * 3600.0 / sums.at(0.9).time, target);
  // ... so it bisected inside them, at most three times.
  ASSERT_FALSE(choice.bisected.empty());
  EXPECT_LE(choice.bisected.size(), 3u);
  for (double alpha : choice.bisected) {
    EXPECT_GT(alpha, 0.5);
    EXPECT_LT(alpha, 0.9);
  }
  EXPECT_EQ(plan.alphas.size(), 2 + choice.bisected.size());
  ASSERT_TRUE(choice.met);
  const LegSums& chosen = sums.at(choice.alpha);
  ASSERT_EQ(chosen.converged, chosen.legs);
  EXPECT_GE(plan.moves * 3600.0 / chosen.time, target);
  EXPECT_NEAR(choice.moves_per_hour, plan.moves * 3600.0 / chosen.time, 1e-9);
  EXPECT_NEAR(choice.energy_per_move, chosen.energy / plan.moves, 1e-6 * std::abs(chosen.energy));
  for (const auto& [alpha, s] : sums) {
    if (s.converged < s.legs || plan.moves * 3600.0 / s.time < target) continue;
    EXPECT_LE(chosen.energy, s.energy) << "alpha " << alpha << " meets the rate for less energy";
  }
  // plan.json and summary.md say so.
  const nlohmann::json json = nlohmann::json::parse(PlanToJson(plan));
  EXPECT_EQ(json["target"]["target"].get<double>(), target);
  EXPECT_TRUE(json["target"]["met"].get<bool>());
  EXPECT_EQ(json["target"]["alpha"].get<double>(), choice.alpha);
  EXPECT_EQ(json["target"]["bisected_alphas"].size(), choice.bisected.size());
  const std::string summary = PlanSummaryMarkdown(plan);
  EXPECT_NE(summary.find("Target 129.00 moves per hour: alpha " + AlphaLabel(choice.alpha) +
                         " is the cheapest plan that meets it"),
            std::string::npos)
      << summary;
}

// A rate above every alpha's: no plan, and no bisection (nothing brackets it).
TEST(PlanBay, TargetRateAboveEveryAlphaReportsNoPlan) {
  Bay bay;
  std::string error;
  ASSERT_TRUE(LoadBay(kSmallBay, &bay, &error)) << error;
  PlanOptions options;
  options.alphas = {0.9};
  options.jobs = 2;
  options.target_moves_per_hour = 1000.0;
  const BayPlan plan = PlanBay(bay, options, &error);
  ASSERT_FALSE(plan.legs.empty()) << error;
  ASSERT_TRUE(plan.target.has_value());
  const LegSums sums = SumLegs(plan).at(0.9);
  ASSERT_EQ(sums.converged, sums.legs);
  EXPECT_LT(plan.moves * 3600.0 / sums.time, 1000.0);
  EXPECT_FALSE(plan.target->met);
  EXPECT_TRUE(plan.target->bisected.empty());
  EXPECT_EQ(plan.alphas, std::vector<double>{0.9});
  const nlohmann::json json = nlohmann::json::parse(PlanToJson(plan));
  EXPECT_FALSE(json["target"]["met"].get<bool>());
  EXPECT_FALSE(json["target"].contains("alpha"));
  EXPECT_NE(PlanSummaryMarkdown(plan).find("Target 1000.00 moves per hour: no alpha tried (0.90)"),
            std::string::npos);
}

TEST(PlanOptions, RefusesATargetRateThatIsNotPositive) {
  PlanOptions options;
  std::string error;
  options.target_moves_per_hour = -5.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("target-moves-per-hour: must be a finite rate > 0"), std::string::npos)
      << error;
  options.target_moves_per_hour = 30.0;
  options.target_bisections = 11;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("target-bisections"), std::string::npos) << error;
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

// A target no alpha reaches: exit 3, said plainly, and the plan written all the same.
TEST_F(PlanCli, TargetNoAlphaReachesIsExitThree) {
  nlohmann::json json = nlohmann::json::parse(ReadFile(kSmallBay));
  json["sequence"] = {{{"from", {{"row", 2}}}, {"to", {{"lane", 0}}}}};
  const std::string bay = (root_ / "one_move.json").string();
  testing::WriteFile(bay, json.dump());
  const testing::Result result =
      Run({"plan", bay, "--jobs", "1", "--target-moves-per-hour", "5000", "--out", Out()});
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("no alpha tried reaches the target of 5000.0 moves per hour"),
            std::string::npos)
      << result.err;
  const nlohmann::json plan = nlohmann::json::parse(ReadFile(fs::path(Out()) / "plan.json"));
  EXPECT_FALSE(plan["target"]["met"].get<bool>());
  const testing::Result bad = Run({"plan", bay, "--target-moves-per-hour", "0", "--out", Out()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--target-moves-per-hour: must be a finite rate > 0"), std::string::npos)
      << bad.err;
}

// The figures: written, whole, in the formats asked for; none with --no-figures.
TEST_F(PlanCli, DrawsTheTradeoffAndTheBayProfile) {
  nlohmann::json json = nlohmann::json::parse(ReadFile(kSmallBay));
  json["sequence"] = {{{"from", {{"row", 2}}}, {"to", {{"lane", 0}}}}};
  const std::string bay = (root_ / "one_move.json").string();
  testing::WriteFile(bay, json.dump());
  const testing::Result result = Run({"plan", bay, "--jobs", "2", "--alphas", "0.5,0.9",
                                      "--format", "png", "--out", Out()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"plan_tradeoff", "bay_profile"}) {
    const fs::path image = fs::path(Out()) / (std::string(name) + ".png");
    ASSERT_TRUE(fs::exists(image)) << image;
    EXPECT_GT(fs::file_size(image), 1000u) << image;
    EXPECT_FALSE(fs::exists(fs::path(Out()) / (std::string(name) + ".svg")));
    // The script holds the data: the profile the laden leg's path, the trade-off both alphas.
    const std::string script = ReadFile(fs::path(Out()) / "gnuplot" / (std::string(name) + ".gp"));
    EXPECT_NE(script.find(std::string(name) == "bay_profile" ? "$move1 << EOD" : "\"0.90\""),
              std::string::npos)
        << script;
  }
  EXPECT_NE(result.out.find("figures: "), std::string::npos) << result.out;

  const testing::Result bare =
      Run({"plan", bay, "--jobs", "1", "--no-figures", "--out", Out()});
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_FALSE(fs::exists(fs::path(Out()) / "bay_profile.png"));
  EXPECT_TRUE(fs::exists(fs::path(Out()) / "plan.json"));
}

// A folder that cannot be replaced (a file stands there) or a bad format: refused before any
// leg is solved, nothing written.
TEST_F(PlanCli, RefusesABadOutputFolderBeforeSolving) {
  const fs::path file = root_ / "a_file";
  testing::WriteFile(file.string(), "not a folder");
  const testing::Result result = Run({"plan", kSmallBay, "--out", file.string()});
  EXPECT_EQ(result.exit_code, 5) << result.err;
  EXPECT_EQ(result.out.find("solves in"), std::string::npos) << result.out;
  EXPECT_EQ(result.err.find("move 1"), std::string::npos) << result.err;  // no leg's progress
  EXPECT_EQ(ReadFile(file), "not a folder");
  const testing::Result format = Run({"plan", kSmallBay, "--format", "jpg", "--out", Out()});
  EXPECT_EQ(format.exit_code, 2) << format.err;
  EXPECT_NE(format.err.find("--format: 'jpg' is not one of png, svg"), std::string::npos)
      << format.err;
  EXPECT_FALSE(fs::exists(Out()));
}

}  // namespace
}  // namespace stsopt
