// `stsopt pareto` end to end: its files, its figures, --jobs, and its refusals.
#include <cmath>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace stsopt::testing {
namespace {

using Json = nlohmann::json;

const std::vector<std::string> kCsvHeader = {
    "alpha",  "status",    "final_time", "energy_trolley", "energy_hoist",
    "energy_total", "objective", "iterations", "wall_s", "dominated", "start",
    "warm_start_alpha"};
const std::vector<std::string> kFigures = {"pareto", "trajectories", "inputs",       "energy",
                                           "hoist_sway", "power",    "time_profiles"};

// A short sweep: nine alphas on a coarse grid in three chains.
std::vector<std::string> ShortSweep(const std::string& out, int jobs, bool verify = false) {
  std::vector<std::string> args = {
      "pareto", "paper", "--alphas", "0.1:0.1:0.9", "--highlight", "0.1,0.5,0.9", "--phases", "spatial", "--intervals",
      "40", "--chain-length", "3", "--jobs", std::to_string(jobs), "--out", out};
  if (!verify) args.push_back("--no-verify");
  return args;
}

class ParetoCli : public CliTest {};

TEST_F(ParetoCli, HelpExplainsEveryOption) {
  const Result result = Run({"pareto", "--help"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const char* option : {"--alphas", "--highlight", "--jobs", "--out", "--format", "--quiet",
                             "--phases", "spatial", "--intervals", "--degree", "--aux-degree", "--chain-length", "--cold",
                             "--no-figures", "--no-verify", "--clearance"})
    EXPECT_NE(result.out.find(option), std::string::npos) << "pareto --help lacks " << option;
  const Result top = Run({"--help"});
  EXPECT_NE(top.out.find("pareto"), std::string::npos) << top.out;
  EXPECT_TRUE(fs::is_empty(work_));
}

TEST_F(ParetoCli, ShortSweepWritesFrontTradeoffsSolutionsAndFigures) {
  // Verified as `solve` is: on this coarse grid the replays dip into the stack before x = 0.9
  // (16-32 mm), so the sweep writes everything and exits 4.
  const Result result = Run(ShortSweep(Out(), 2, /*verify=*/true));
  ASSERT_EQ(result.exit_code, 4) << result.err;
  EXPECT_NE(result.err.find("NOT verified"), std::string::npos) << result.err;
  const fs::path out = Out();
  // Every NOT verified highlighted solution is named, and the next step follows the deepest.
  {
    const Json front = Json::parse(ReadFile(out / "pareto.json"));
    double deepest = 1e300;
    std::string deepest_alpha;
    int failing = 0;
    for (const Json& h : front["highlighted"]) {
      const std::string dir = h["directory"].get<std::string>();
      const Json solution = Json::parse(ReadFile(out / dir / "solution.json"));
      if (solution["verification"]["verified"].get<bool>()) continue;
      ++failing;
      const std::string alpha = dir.substr(6);  // alpha-0.50
      EXPECT_NE(result.err.find("the solution at alpha " + alpha + " is NOT verified"),
                std::string::npos) << alpha << "\n" << result.err;
      const double clearance =
          solution["verification"]["drive_replay"]["clearance"]["min"].get<double>();
      if (clearance < deepest) deepest = clearance, deepest_alpha = alpha;
    }
    ASSERT_GE(failing, 2) << result.err;  // the coarse grid fails more than one
    EXPECT_NE(result.err.find("the next step follows this one, the deepest"), std::string::npos)
        << result.err;
    const size_t advice = result.err.find("stsopt: next step");
    const size_t named = result.err.find("the solution at alpha " + deepest_alpha +
                                         " is NOT verified");
    ASSERT_NE(advice, std::string::npos) << result.err;
    EXPECT_LT(named, advice) << result.err;
    const size_t after = result.err.find("is NOT verified", result.err.find('\n', named));
    EXPECT_TRUE(after == std::string::npos || after > advice)
        << "the deepest comes last, right before its next step:\n" << result.err;
  }

  // pareto.csv: the documented header, one converged row per alpha, ascending.
  EXPECT_EQ(SplitFields(SplitLines(ReadFile(out / "pareto.csv"))[0]), kCsvHeader);
  const auto rows = ReadCsv(out / "pareto.csv");
  ASSERT_EQ(rows.size(), 9u);
  std::map<std::string, std::map<std::string, std::string>> by_alpha;
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].at("status"), "converged") << i;
    EXPECT_NEAR(std::stod(rows[i].at("alpha")), 0.1 * (i + 1), 1e-12);
    EXPECT_NEAR(std::stod(rows[i].at("energy_total")),
                std::stod(rows[i].at("energy_trolley")) + std::stod(rows[i].at("energy_hoist")),
                1e-12);
    by_alpha[rows[i].at("alpha")] = rows[i];
  }

  // pareto.json holds the same points.
  const Json json = Json::parse(ReadFile(out / "pareto.json"));
  ASSERT_EQ(json["points"].size(), 9u);
  for (size_t i = 0; i < rows.size(); ++i) {
    const Json& point = json["points"][i];
    EXPECT_DOUBLE_EQ(point["alpha"].get<double>(), std::stod(rows[i].at("alpha")));
    EXPECT_DOUBLE_EQ(point["final_time"].get<double>(), std::stod(rows[i].at("final_time")));
    EXPECT_DOUBLE_EQ(point["energy_total"].get<double>(), std::stod(rows[i].at("energy_total")));
    EXPECT_EQ(point["dominated"].get<bool>(), rows[i].at("dominated") == "true");
  }

  // tradeoff.md: every "alpha = a uses X % less energy than alpha = b and takes Y % longer"
  // agrees with pareto.csv to the printed digit.
  const std::string md = ReadFile(out / "tradeoff.md");
  const std::regex sentence(
      R"(alpha = ([0-9.]+) uses ([0-9.]+) % less energy than alpha = ([0-9.]+) and takes ([0-9.]+) % longer)");
  int sentences = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), sentence); it != std::sregex_iterator();
       ++it) {
    const auto& slow = by_alpha.at((*it)[1].str());
    const auto& fast = by_alpha.at((*it)[3].str());
    const double e = std::stod(slow.at("energy_total")), e_ref = std::stod(fast.at("energy_total"));
    const double t = std::stod(slow.at("final_time")), t_ref = std::stod(fast.at("final_time"));
    EXPECT_NEAR(std::stod((*it)[2].str()), 100 * (e_ref - e) / e_ref, 0.05 + 1e-9) << (*it)[0];
    EXPECT_NEAR(std::stod((*it)[4].str()), 100 * (t - t_ref) / t_ref, 0.05 + 1e-9) << (*it)[0];
    ++sentences;
  }
  EXPECT_EQ(sentences, 3) << md;
  // ... and each highlighted solution's E(x_end) and final time, as in pareto.json.
  ASSERT_EQ(json["highlighted"].size(), 3u);
  for (const Json& h : json["highlighted"]) {
    const std::string dir = h["directory"].get<std::string>();
    const Json solution = Json::parse(ReadFile(out / dir / "solution.json"));
    EXPECT_DOUBLE_EQ(solution["final_time"].get<double>(), h["final_time"].get<double>());
    EXPECT_DOUBLE_EQ(solution["energy"]["total"].get<double>(), h["energy_end"].get<double>());
    EXPECT_TRUE(fs::exists(out / dir / "trajectory.csv"));
    // The verdict is the solution file's own, and pareto.json repeats it.
    ASSERT_TRUE(solution["verification"].is_object()) << dir;
    EXPECT_EQ(h["verified"].get<bool>(), solution["verification"]["verified"].get<bool>());
    EXPECT_EQ(h["verified"].get<bool>(),
              solution["verification"]["drive_replay"]["clearance"]["min"].get<double>() >= 0)
        << dir;
    // A NOT verified solution's numbers are marked.
    const char* mark = h["verified"].get<bool>() ? "" : " *";
    char row[64];
    std::snprintf(row, sizeof(row), "| %s | %.4f%s | %.4g%s |", dir.substr(6).c_str(),
                  h["final_time"].get<double>(), mark, h["energy_end"].get<double>(), mark);
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  }
  EXPECT_TRUE(fs::is_directory(out / "alpha-0.50"));
  // Lab scale: joules in the texts, as in the files.
  EXPECT_NE(md.find("| alpha | final time [s] | E(x_end) [J] | E_T [J] | E_H [J] |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("energy saved [J]"), std::string::npos) << md;
  EXPECT_NE(result.out.find(" J; "), std::string::npos) << result.out;

  // Every figure in both formats: a real PNG / SVG of sensible size (gnuplot said nothing on
  // stderr, or the command would have failed).
  for (const std::string& name : kFigures) {
    const std::string png = ReadFile(out / (name + ".png"));
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
    EXPECT_EQ(png.substr(12, 4), "IHDR") << name;
    EXPECT_GT(png.size(), 10000u) << name;
    const std::string svg = ReadFile(out / (name + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
    EXPECT_GT(svg.size(), 10000u) << name;
    EXPECT_TRUE(fs::exists(out / "gnuplot" / (name + ".gp"))) << name;
    // Every verified highlight is drawn with its drive replay (the front has none).
    const std::string script = ReadFile(out / "gnuplot" / (name + ".gp"));
    EXPECT_EQ(script.find("$r0a2 << EOD") != std::string::npos, name != "energy" &&
              name != "power" && name != "pareto") << name;
  }
  // Positive energies: the front relative to the fastest, as the paper draws it.
  EXPECT_NE(ReadFile(out / "gnuplot" / "pareto.gp").find("energy relative to alpha = 0.90"),
            std::string::npos);
  EXPECT_NE(ReadFile(out / "gnuplot" / "inputs.gp").find("trolley force F_T [N]"),
            std::string::npos);
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos);
  EXPECT_NE(result.out.find("figures:"), std::string::npos) << result.out;
}

TEST_F(ParetoCli, TwoJobsWriteTheSameFrontAsOne) {
  const Result one = Run(ShortSweep((work_ / "one").string(), 1));
  const Result two = Run(ShortSweep((work_ / "two").string(), 2));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  auto a = ReadCsv(work_ / "one" / "pareto.csv");
  auto b = ReadCsv(work_ / "two" / "pareto.csv");
  ASSERT_EQ(a.size(), 9u);
  for (auto& row : a) row.erase("wall_s");
  for (auto& row : b) row.erase("wall_s");
  EXPECT_EQ(a, b);
  EXPECT_EQ(ReadFile(work_ / "one" / "alpha-0.50" / "trajectory.csv"),
            ReadFile(work_ / "two" / "alpha-0.50" / "trajectory.csv"));
}

TEST_F(ParetoCli, ALoadingMoveSweepsLikeItsMirrorImageInItsOwnCoordinates) {
  // The paper reflected about x = 0.5 (ship at 1, quay at 0), through the worker processes.
  Json loading = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  loading["name"] = "loading";
  loading["start"]["x"] = 1.0;
  loading["end"]["x"] = 0.0;
  Json stacks = Json::array();
  for (auto it = loading["stacks"].rbegin(); it != loading["stacks"].rend(); ++it)
    stacks.push_back({{"from", 1.0 - (*it)["to"].get<double>()},
                      {"to", 1.0 - (*it)["from"].get<double>()}, {"height", (*it)["height"]}});
  loading["stacks"] = stacks;
  WriteFile(root_ / "loading.json", loading.dump(2));
  auto sweep = [&](const std::string& scenario, const std::string& out) {
    return Run({"pareto", scenario, "--alphas", "0.3,0.6,0.9", "--highlight", "0.3,0.9",
                "--phases", "spatial", "--intervals", "30", "--jobs", "2", "--chain-length", "2", "--no-verify",
                "--format", "svg", "--out", out});
  };
  const Result mirrored = sweep((root_ / "loading.json").string(), Out());
  ASSERT_EQ(mirrored.exit_code, 0) << mirrored.err;
  const Result original = sweep("paper", (work_ / "paper").string());
  ASSERT_EQ(original.exit_code, 0) << original.err;
  const auto a = ReadCsv(work_ / "paper" / "pareto.csv"), b = ReadCsv(fs::path(Out()) / "pareto.csv");
  ASSERT_EQ(b.size(), 3u);
  ASSERT_EQ(a.size(), 3u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].at("status"), "converged");
    for (const char* field : {"final_time", "energy_total", "objective"})
      EXPECT_NEAR(std::stod(b[i].at(field)), std::stod(a[i].at(field)), 1e-6) << field << " " << i;
  }
  // The highlighted trajectories run from x_p = 1 down to 0 with a negative speed.
  const std::vector<std::string> lines = SplitLines(ReadFile(fs::path(Out()) / "alpha-0.30" /
                                                             "trajectory.csv"));
  ASSERT_GT(lines.size(), 3u);
  EXPECT_EQ(SplitFields(lines[1])[0], "1");
  EXPECT_EQ(SplitFields(lines.back())[0], "0");
  for (size_t i = 1; i < lines.size(); ++i) EXPECT_LE(std::stod(SplitFields(lines[i])[2]), 0.0);
  // The figure keeps x growing to the right.
  EXPECT_NE(ReadFile(fs::path(Out()) / "gnuplot" / "trajectories.gp").find("set xrange [0:1]"),
            std::string::npos);
  const Result verify = Run({"verify", (fs::path(Out()) / "alpha-0.30").string()});
  EXPECT_TRUE(verify.exit_code == 0 || verify.exit_code == 4) << verify.err;
  // Both replays run the loading move in its own coordinates.
  EXPECT_NE(verify.out.find("drive replay"), std::string::npos) << verify.out;
  EXPECT_NE(verify.out.find("open-loop replay"), std::string::npos) << verify.out;
}

TEST_F(ParetoCli, PlainProgressLinesWhenNotATerminal) {
  const Result result = Run({"pareto", "paper", "--alphas", "0.4,0.5", "--highlight", "0.5",
                             "--phases", "spatial", "--intervals", "20", "--jobs", "1", "--no-figures", "--no-verify",
                             "--out", Out()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("1/2 alpha 0.40 converged, cold"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("2/2 alpha 0.50 converged, warm"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find('\r'), std::string::npos) << "no bar redrawing into a log";
  EXPECT_FALSE(fs::exists(work_ / "out" / "pareto.png"));

  const Result quiet = Run({"pareto", "paper", "--alphas", "0.5", "--highlight", "0.5",
                            "--phases", "spatial", "--intervals", "20", "--no-figures", "--no-verify", "--quiet",
                            "--out", Out()});
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(quiet.out, "");
}

// Without --highlight the highlights follow the alphas: the ends and the middle one.
TEST_F(ParetoCli, DefaultHighlightsAreTheEndsAndTheMiddleOfTheAlphasGiven) {
  const std::vector<std::pair<std::string, std::vector<double>>> cases = {
      {"0.3,0.5", {0.3, 0.5}}, {"0.5,0.2,0.4,0.3", {0.2, 0.3, 0.5}}};
  for (const auto& [alphas, expected] : cases) {
    fs::remove_all(Out());
    const Result result = Run({"pareto", "paper", "--alphas", alphas, "--phases", "spatial", "--intervals", "20",
                               "--jobs", "1", "--no-figures", "--no-verify", "--quiet", "--out",
                               Out()});
    ASSERT_EQ(result.exit_code, 0) << alphas << ": " << result.err;
    const Json front = Json::parse(ReadFile(fs::path(Out()) / "pareto.json"));
    std::vector<double> highlighted;
    for (const Json& h : front.at("highlighted")) highlighted.push_back(h.at("alpha"));
    EXPECT_EQ(highlighted, expected) << alphas;
    EXPECT_TRUE(fs::is_directory(fs::path(Out()) / "alpha-0.30")) << alphas;
  }
}

// A lowering transfer (depth 0.2 to 0.4) regenerates more than it uses: every energy is
// negative, and the trade-offs must still say "less" for the lower energy (issue 15).
TEST_F(ParetoCli, TradeoffsOfNegativeEnergiesFollowThePointsEnergies) {
  Json scenario = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  scenario["start"]["depth"] = 0.2;
  scenario["end"]["depth"] = 0.4;
  const fs::path file = root_ / "lowering.json";
  WriteFile(file, scenario.dump(2));
  const Result result = Run({"pareto", file.string(), "--alphas", "0.2,0.5,0.9", "--highlight",
                             "0.2,0.5,0.9", "--phases", "spatial", "--intervals", "20", "--jobs", "1", "--no-figures",
                             "--no-verify", "--quiet", "--out", Out()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::map<double, double> energy;  // alpha -> energy_total, from pareto.csv
  for (const auto& row : ReadCsv(work_ / "out" / "pareto.csv")) {
    energy[std::stod(row.at("alpha"))] = std::stod(row.at("energy_total"));
    EXPECT_LT(std::stod(row.at("energy_total")), 0) << "the premise: net regeneration";
    EXPECT_EQ(row.at("dominated"), "false");
  }
  const Json front = Json::parse(ReadFile(work_ / "out" / "pareto.json"));
  ASSERT_EQ(front.at("tradeoffs").size(), 3u);
  const std::string md = ReadFile(work_ / "out" / "tradeoff.md");
  for (const Json& t : front.at("tradeoffs")) {
    const double e = energy.at(t.at("alpha").get<double>());
    const double e_ref = energy.at(t.at("reference_alpha").get<double>());
    const std::string sentence = t.at("sentence");
    const std::string word = e < e_ref ? "% less energy" : "% more energy";
    EXPECT_NE(sentence.find(word), std::string::npos) << sentence << " (" << e << " J against "
                                                      << e_ref << " J)";
    EXPECT_NEAR(t.at("energy_saving_percent").get<double>(),
                100.0 * (e_ref - e) / std::fabs(e_ref), 1e-9);
    EXPECT_NE(md.find(sentence), std::string::npos) << md;
  }
}

struct BadArguments {
  std::vector<std::string> args;
  std::vector<std::string> mentions;
};

const BadArguments kBadArguments[] = {
    {{"--alphas", "0,0.5"}, {"alphas", "outside (0, 1]"}},
    {{"--alphas", "0.5,1.5"}, {"alphas", "outside (0, 1]"}},
    {{"--alphas", ""}, {"alphas", "empty"}},
    {{"--alphas", "0.1,,0.5"}, {"alphas", "empty"}},
    {{"--alphas", "0.1:0.1"}, {"alphas", "start:step:stop"}},
    {{"--alphas", "0.1:0:0.9"}, {"alphas", "step"}},
    {{"--alphas", "0.9:0.1:0.1"}, {"alphas", "ends before it starts"}},
    {{"--alphas", "a,b"}, {"alphas", "not a number"}},
    {{"--alphas", "0.5,0.5"}, {"alphas", "twice"}},
    {{"--highlight", "0.555"}, {"highlight", "not one of the alphas"}},
    {{"--jobs", "0"}, {"jobs", ">= 1"}},
    {{"--chain-length", "0"}, {"chain_length", ">= 1"}},
    {{"--format", "jpg"}, {"--format:", "jpg"}},
    {{"--phases", "spatial", "--intervals", "1"}, {"intervals"}},
};

class ParetoCliBadArguments : public CliTest,
                              public ::testing::WithParamInterface<BadArguments> {};

TEST_P(ParetoCliBadArguments, ExitTwoNameTheCulpritWriteNothing) {
  std::vector<std::string> args = {"pareto", "paper", "--out", Out()};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  ExpectBadInput(Run(args), GetParam().mentions, work_);
}

INSTANTIATE_TEST_SUITE_P(Pareto, ParetoCliBadArguments, ::testing::ValuesIn(kBadArguments));

}  // namespace
}  // namespace stsopt::testing
