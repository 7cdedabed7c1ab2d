// The figures on the command line: `solve` draws its solution with the drive replay beside the
// plan, a one-point front draws, the front goes absolute when an energy is <= 0, and the axes
// and texts read kWh, kW and kN at crane scale (J, W and N at lab scale). The scripts are
// checked against the numbers of the files; that gnuplot ran on each without a word on stderr
// is what the command's exit code says.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace stsopt::testing {
namespace {

using Json = nlohmann::json;

const std::vector<std::string> kSolutionFigures = {"trajectories", "inputs",        "energy",
                                                   "hoist_sway",   "power",         "time_profiles",
                                                   "grid_power"};

// The rows of the datablock $name in a gnuplot script.
std::vector<std::vector<double>> DataBlock(const std::string& script, const std::string& name) {
  std::vector<std::vector<double>> rows;
  const size_t begin = script.find("$" + name + " << EOD\n");
  if (begin == std::string::npos) return rows;
  const std::vector<std::string> lines = SplitLines(script.substr(begin));
  for (size_t i = 1; i < lines.size() && lines[i] != "EOD"; ++i) {
    std::vector<double> row;
    for (const std::string& field : SplitFields(lines[i], ' ')) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class FiguresCli : public CliTest {
 protected:
  std::string Script(const std::string& name) const {
    return ReadFile(fs::path(Out()) / "gnuplot" / (name + ".gp"));
  }
};

TEST_F(FiguresCli, SolveDrawsItsSolutionAndTheDriveReplayBesideThePlan) {
  // The paper at N = 20: converged, not verified (the drive replay dips into a stack): exit 4,
  // and the figures are drawn all the same.
  const Result result = Run({"solve", "paper", "--phases", "spatial", "--intervals", "20", "--format", "svg", "--out",
                             Out()});
  ASSERT_EQ(result.exit_code, 4) << result.err;
  for (const std::string& name : kSolutionFigures) {
    const std::string svg = ReadFile(fs::path(Out()) / (name + ".svg"));
    EXPECT_TRUE(Contains(svg, "</svg>")) << name;
    EXPECT_FALSE(fs::exists(fs::path(Out()) / (name + ".png"))) << name;
    EXPECT_TRUE(Contains(Script(name), "alpha = 0.50")) << name;
  }
  EXPECT_TRUE(Contains(result.out, "figures: " + Out() + "/trajectories.svg")) << result.out;

  // The replay drawn is the one the verification measured: it ends where solution.json says
  // the drive replay ends, and it is not the plan (which ends on the target).
  const Json solution = Json::parse(ReadFile(fs::path(Out()) / "solution.json"));
  const Json& scenario = solution.at("scenario");
  const Json& end_error = solution.at("verification").at("drive_replay").at("end_error");
  const std::string trajectories = Script("trajectories");
  EXPECT_TRUE(Contains(trajectories, "drive replay (dashed)"));
  const auto replay = DataBlock(trajectories, "r0a0");
  const auto plan = DataBlock(trajectories, "q0a0");
  ASSERT_GT(replay.size(), 100u);
  ASSERT_GT(plan.size(), 20u);
  const double x_end = scenario.at("end").at("x").get<double>();
  const double height_end = scenario.at("rail_height").get<double>() -
                            scenario.at("end").at("depth").get<double>();
  EXPECT_NEAR(replay.back()[0], x_end + end_error.at("position").get<double>(), 1e-9);
  EXPECT_NEAR(replay.back()[1], height_end - end_error.at("depth").get<double>(), 1e-9);
  EXPECT_NEAR(plan.back()[0], x_end, 1e-9);
  EXPECT_NEAR(plan.back()[1], height_end, 1e-9);
  EXPECT_GT(std::fabs(replay.back()[1] - plan.back()[1]), 1e-4) << "the replay is not the plan";

  // Lab scale: SI on every axis.
  EXPECT_TRUE(Contains(Script("inputs"), "trolley force F_T [N]"));
  EXPECT_TRUE(Contains(Script("inputs"), "hoist force F_H [N]"));
  EXPECT_TRUE(Contains(Script("energy"), "energy E_T + E_H [J]"));
  for (const char* label : {"trolley power P_T [W]", "hoist power P_H [W]",
                            "grid power P_{grid} [W]"})
    EXPECT_TRUE(Contains(Script("power"), label)) << label;
}

TEST_F(FiguresCli, SolveWithoutReplayOrWithoutFigures) {
  // --no-verify: the plan alone.
  ASSERT_EQ(Run({"solve", "paper", "--phases", "spatial", "--intervals", "20", "--no-verify", "--format", "png",
                 "--out", Out(), "--quiet"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(fs::path(Out()) / "trajectories.png"));
  EXPECT_FALSE(Contains(Script("trajectories"), "drive replay"));
  EXPECT_TRUE(DataBlock(Script("trajectories"), "r0a0").empty());

  // --no-figures: the solution only.
  fs::remove_all(Out());
  ASSERT_EQ(Run({"solve", "paper", "--phases", "spatial", "--intervals", "20", "--no-figures", "--out", Out(),
                 "--quiet"}).exit_code, 4);
  EXPECT_EQ(FilesWritten(), (std::vector<std::string>{"out/solution.json", "out/trajectory.csv"}));
}

// A rerun replaces every figure the last one drew (grid_power and energy_shares were once not
// known as stsopt's, and the rerun refused the folder with exit 5).
TEST_F(FiguresCli, ARerunIntoTheSameFolderReplacesEveryFigure) {
  for (int run = 0; run < 2; ++run) {
    EXPECT_EQ(Run({"solve", "paper", "--phases", "spatial", "--intervals", "20", "--no-verify",
                   "--format", "svg", "--quiet", "--out", Out()}).exit_code, 0) << run;
    EXPECT_TRUE(fs::exists(fs::path(Out()) / "grid_power.svg"));
  }
  fs::remove_all(Out());
  for (int run = 0; run < 2; ++run) {
    EXPECT_EQ(Run({"pareto", "paper", "--alphas", "0.3,0.9", "--phases", "spatial",
                   "--intervals", "20", "--no-verify", "--format", "svg", "--quiet", "--out",
                   Out()}).exit_code, 0) << run;
    EXPECT_TRUE(fs::exists(fs::path(Out()) / "energy_shares.svg"));
  }
}

TEST_F(FiguresCli, SolveRefusesAnUnknownFormatBeforeSolving) {
  const Result result = Run({"solve", "paper", "--format", "jpg", "--out", Out()});
  ExpectBadInput(result, {"--format: 'jpg' is not one of png, svg"}, work_);
  // The option the user typed, not the library's field name.
  EXPECT_EQ(result.err.find("formats"), std::string::npos) << result.err;
}

TEST_F(FiguresCli, AOnePointFrontDrawsEveryFigure) {
  // Used to exit 5: gnuplot warned "empty x range" on the front of a single point.
  const Result result = Run({"pareto", "paper", "--alphas", "0.3", "--highlight", "0.3",
                             "--phases", "spatial", "--intervals", "20", "--no-verify", "--format", "svg", "--out",
                             Out()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"pareto", "energy_shares", "trajectories", "inputs", "energy",
                           "hoist_sway", "power", "time_profiles", "grid_power"})
    EXPECT_TRUE(Contains(ReadFile(fs::path(Out()) / (std::string(name) + ".svg")), "</svg>"))
        << name;
  // The range is set around the point: 1 (its own time over itself) +- 5 %.
  EXPECT_TRUE(Contains(Script("pareto"), "set xrange [0.95:1.05]")) << Script("pareto");
}

// Each row of the front's datablock is (t_f / t_scale, E / e_scale) of a pareto.csv row.
void ExpectFront(const std::string& script, const fs::path& csv, double t_scale,
                 double e_scale) {
  const auto front = DataBlock(script, "front");
  const auto rows = ReadCsv(csv);
  ASSERT_EQ(front.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(front[i][0], std::stod(rows[i].at("final_time")) / t_scale, 1e-8) << i;
    EXPECT_NEAR(front[i][1], std::stod(rows[i].at("energy_total")) / e_scale, 1e-8) << i;
  }
}

TEST_F(FiguresCli, ThePositiveFrontIsRelativeAFrontWithEnergiesBelowZeroAbsolute) {
  const std::vector<std::string> sweep = {"--alphas", "0.3,0.9", "--phases", "spatial", "--intervals", "20",
                                          "--no-verify", "--format", "svg", "--quiet"};
  std::vector<std::string> args = {"pareto", "paper", "--out", Out()};
  args.insert(args.end(), sweep.begin(), sweep.end());
  ASSERT_EQ(Run(args).exit_code, 0);
  const auto rows = ReadCsv(fs::path(Out()) / "pareto.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(Contains(Script("pareto"), "energy relative to alpha = 0.90"));
  ExpectFront(Script("pareto"), fs::path(Out()) / "pareto.csv",
              std::stod(rows[0].at("final_time")), std::stod(rows[1].at("energy_total")));

  // Lowered from depth 0.2 to 0.4 the transfer regenerates more than it uses (issue 15).
  Json lowering = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  lowering["start"]["depth"] = 0.2;
  lowering["end"]["depth"] = 0.4;
  WriteFile(root_ / "lowering.json", lowering.dump(2));
  fs::remove_all(Out());
  args[1] = (root_ / "lowering.json").string();
  ASSERT_EQ(Run(args).exit_code, 0);
  for (const auto& row : ReadCsv(fs::path(Out()) / "pareto.csv"))
    ASSERT_LT(std::stod(row.at("energy_total")), 0) << "the premise: net regeneration";
  const std::string script = Script("pareto");
  EXPECT_TRUE(Contains(script, "set xlabel \"final time t_f [s]\"")) << script;
  EXPECT_TRUE(Contains(script, "set ylabel \"energy E [J] (absolute")) << script;
  EXPECT_FALSE(Contains(script, "relative"));
  ExpectFront(script, fs::path(Out()) / "pareto.csv", 1.0, 1.0);
}

// The paper with lossy drives, auxiliaries, a grid limit and a lossless DC-bus store.
Json LossyPaperWithAStore() {
  Json json = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  json["drives"] = {{"auxiliary_power", 0.05},
                    {"hoist", {{"motoring_efficiency", 0.9}, {"copper_loss", 3e-3}}},
                    {"storage", {{"capacity", 1.0}, {"power", 3.0}, {"efficiency", 1.0},
                                 {"initial_charge", 0.5}}}};
  json["limits"]["grid_power"] = 4.5;
  return json;
}

TEST_F(FiguresCli, TheEnergySharesAddUpToTheGridEnergyAndTheGridPowerIsTrajectoryCsvs) {
  WriteFile(root_ / "stored.json", LossyPaperWithAStore().dump(2));
  ASSERT_EQ(Run({"pareto", (root_ / "stored.json").string(), "--alphas", "0.3,0.9",
                 "--highlight", "0.3,0.9", "--phases", "spatial", "--intervals", "20",
                 "--no-verify", "--format", "svg", "--quiet", "--out", Out()})
                .exit_code, 0);
  EXPECT_TRUE(Contains(ReadFile(fs::path(Out()) / "energy_shares.svg"), "</svg>"));
  const std::string script = Script("energy_shares");
  const Json highlighted =
      Json::parse(ReadFile(fs::path(Out()) / "pareto.json")).at("highlighted");
  ASSERT_EQ(highlighted.size(), 2u);
  // Bar j's parts (the last column, J at lab scale) sum to the grid energy of highlight j.
  std::vector<double> sums(2, 0.0);
  size_t parts = 0;
  for (;; ++parts) {
    const auto rows = DataBlock(script, "share" + std::to_string(parts));
    if (rows.empty()) break;
    for (const auto& row : rows) sums.at(static_cast<size_t>(row[0])) += row[6];
  }
  EXPECT_GE(parts, 4u) << "auxiliaries, copper, conversion and the motion at least";
  for (const char* name : {"auxiliaries", "copper", "conversion", "motion"})
    EXPECT_TRUE(Contains(script, std::string("title \"") + name + "\"")) << name;
  const auto totals = DataBlock(script, "total");
  ASSERT_EQ(totals.size(), 2u);
  for (size_t j = 0; j < 2; ++j) {
    const double energy = highlighted[j].at("energy_end").get<double>();
    EXPECT_NEAR(sums[j], energy, 1e-8 * std::fabs(energy)) << j;
    EXPECT_NEAR(totals[j][1], energy, 1e-8 * std::fabs(energy)) << j;
    double parts_sum = 0.0;
    for (const auto& [name, part] : highlighted[j].at("energy_parts").items())
      parts_sum += part.get<double>();
    EXPECT_NEAR(parts_sum, energy, 1e-12 * std::fabs(energy)) << j;
  }
  EXPECT_TRUE(Contains(ReadFile(fs::path(Out()) / "tradeoff.md"), "## Where the energy goes"));

  // The grid power drawn against time is trajectory.csv's P_grid; the bus demand beside it
  // is P_grid - P_storage, and the limit is drawn.
  const std::string grid = Script("grid_power");
  EXPECT_TRUE(Contains(grid, "grid power limit"));
  const auto rows = ReadCsv(fs::path(Out()) / "alpha-0.30" / "trajectory.csv");
  const auto drawn = DataBlock(grid, "q0a0"), bus = DataBlock(grid, "q1a0");
  ASSERT_EQ(drawn.size(), rows.size());
  ASSERT_EQ(bus.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const double p_grid = std::stod(rows[i].at("P_grid"));
    EXPECT_NEAR(drawn[i][0], std::stod(rows[i].at("t")), 1e-9) << i;
    EXPECT_NEAR(drawn[i][1], p_grid, 1e-9 * std::max(1.0, std::fabs(p_grid))) << i;
    EXPECT_NEAR(bus[i][1], p_grid - std::stod(rows[i].at("P_storage")), 1e-8) << i;
  }
}

TEST_F(FiguresCli, RealScaleAxesAndTextsReadKilowattHoursKilowattsAndKilonewtons) {
  // The 65 t discharge lowers the box 30 m and regenerates: every energy is negative. As one
  // spatial phase without its lifts (the preset has timed ends), so that the inputs are drawn
  // one step per interval of the N = 30 grid below.
  WriteSinglePhasePreset("post-panamax-discharge", root_ / "post-panamax-spatial.json");
  const Result result = Run({"pareto", "../post-panamax-spatial.json", "--alphas", "0.5,0.9",
                             "--phases", "spatial", "--intervals", "30", "--jobs", "1", "--format", "svg", "--out",
                             Out()});
  ASSERT_TRUE(result.exit_code == 0 || result.exit_code == 4) << result.err;
  const fs::path out = Out();
  const auto rows = ReadCsv(out / "pareto.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) ASSERT_LT(std::stod(row.at("energy_total")), -3.6e6) << "premise";

  EXPECT_TRUE(Contains(Script("pareto"), "energy E [kWh] (absolute"));
  ExpectFront(Script("pareto"), out / "pareto.csv", 1.0, 3.6e6);
  EXPECT_TRUE(Contains(Script("energy"), "energy E_T + E_H [kWh]"));
  for (const char* label : {"trolley power P_T [kW]", "hoist power P_H [kW]",
                            "grid power P_{grid} [kW]"})
    EXPECT_TRUE(Contains(Script("power"), label)) << label;
  for (const char* label : {"trolley force F_T [kN]", "hoist force F_H [kN]"})
    EXPECT_TRUE(Contains(Script("inputs"), label)) << label;
  EXPECT_TRUE(Contains(Script("hoist_sway"), "rope length l [m]"));
  EXPECT_TRUE(Contains(Script("time_profiles"), "time t [s]"));

  // The hoist force drawn for alpha 0.50 (the first highlight) is trajectory.csv's (SI) in kN,
  // one step per interval; the replay's beside it too.
  const std::vector<std::string> lines = SplitLines(ReadFile(out / "alpha-0.50" /
                                                             "trajectory.csv"));
  const std::vector<std::string> header = SplitFields(lines.at(0));
  const size_t f_h = std::find(header.begin(), header.end(), "F_H") - header.begin();
  ASSERT_LT(f_h, header.size());
  const auto drawn = DataBlock(Script("inputs"), "q1a0");
  ASSERT_EQ(drawn.size(), 31u);  // the 31 interval ends of N = 30 (degree 1 adds one point each)
  EXPECT_NEAR(drawn.front()[1], std::stod(SplitFields(lines.at(1))[f_h]) / 1e3, 1e-6);  // 10 digits
  EXPECT_FALSE(DataBlock(Script("inputs"), "r1a0").empty());

  // The texts: kWh in tradeoff.md, the sweep's summary, the trade-off table; the files SI.
  const std::string md = ReadFile(out / "tradeoff.md");
  EXPECT_TRUE(Contains(md, "| alpha | final time [s] | E(x_end) [kWh] | E_T [kWh] | E_H [kWh] |"))
      << md;
  EXPECT_TRUE(Contains(md, "energy saved [kWh]")) << md;
  // A NOT verified solution's numbers are marked.
  const bool verified = Json::parse(ReadFile(out / "alpha-0.50" / "solution.json"))
                            .at("verification").at("verified").get<bool>();
  const char* mark = verified ? "" : " *";
  char row[96];
  std::snprintf(row, sizeof(row), "| 0.50 | %.4f%s | %.4g%s |",
                std::stod(rows[0].at("final_time")), mark,
                std::stod(rows[0].at("energy_total")) / 3.6e6, mark);
  EXPECT_TRUE(Contains(md, row)) << row << "\n" << md;
  std::snprintf(row, sizeof(row), "alpha 0.50   final time %.4f s, energy %.4g kWh",
                std::stod(rows[0].at("final_time")), std::stod(rows[0].at("energy_total")) / 3.6e6);
  EXPECT_TRUE(Contains(result.out, row)) << row << "\n" << result.out;
  const Json front = Json::parse(ReadFile(out / "pareto.json"));
  EXPECT_DOUBLE_EQ(front.at("points")[0].at("energy_total").get<double>(),
                   std::stod(rows[0].at("energy_total")));
  EXPECT_LT(front.at("points")[0].at("energy_total").get<double>(), -3.6e6) << "J in the file";
}

}  // namespace
}  // namespace stsopt::testing
