// The command line end to end: the real stsopt binary, its exit codes, messages and files.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <regex>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

#include "stsopt/io.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"
#include "transcription/trajectory_points.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Issue 2's trajectory columns, spelled out here rather than taken from the library, so that a
// change of the library's table shows up as a failure.
const std::vector<std::string> kColumns = {
    "x_p", "t",   "dx_p", "y_p", "dy_p", "l",   "dl",  "theta",        "dtheta",   "E_T",
    "E_H", "F_T", "F_H",  "P_T", "P_H",  "z_T", "z_H", "stack_height", "clearance",
    "trolley_speed", "P_grid", "phase", "P_storage", "SOC"};

const std::vector<std::string> kSolveOptions = {
    "--alpha", "--phases", "spatial", "--intervals",    "--degree", "--aux-degree",  "--grid",
    "--grading", "--out",        "--ipopt-option", "--quiet", "--print-level", "--no-verify",
    "--no-figures", "--format", "--clearance"};
const std::vector<std::string> kVerifyOptions = {"--write", "--quiet"};

constexpr int kIntervals = 20;  // small, so that every solve here takes a fraction of a second

// The documented exit codes, spelled out here rather than taken from the app.
constexpr int kExitSolved = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNotVerified = 4;

using stsopt::testing::CliTest;
using stsopt::testing::ExpectBadInput;
using stsopt::testing::Quote;
using stsopt::testing::ReadFile;
using stsopt::testing::Result;
using stsopt::testing::SplitFields;
using stsopt::testing::SplitLines;
using stsopt::testing::WriteFile;

std::string Join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string joined;
  for (size_t i = 0; i < parts.size(); ++i) joined += (i == 0 ? "" : separator) + parts[i];
  return joined;
}

// The first number after `label` in `text` (case-insensitive), NaN when there is none.
double NumberAfter(const std::string& text, const std::string& label) {
  const std::regex pattern(label + R"(\s*[:=]?\s*([-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?))",
                           std::regex::icase);
  std::smatch match;
  if (!std::regex_search(text, match, pattern)) return std::nan("");
  return std::stod(match[1].str());
}

TEST_F(CliTest, TopLevelHelpExplainsEveryOption) {
  const Result result = Run({"--help"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("solve"), std::string::npos) << result.out;
  // The help is the place where a user learns the exit codes.
  EXPECT_NE(result.out.find("Exit codes"), std::string::npos) << result.out;
  for (const std::string& code : {"0 solved", "2 bad input", "3 the solver", "4 converged but NOT"})
    EXPECT_NE(result.out.find(code), std::string::npos) << "--help lacks exit code " << code;
  EXPECT_NE(result.out.find("verify"), std::string::npos) << result.out;
  for (const std::string& option : kSolveOptions)
    EXPECT_NE(result.out.find(option), std::string::npos) << "--help lacks " << option;
  for (const std::string& option : kVerifyOptions)
    EXPECT_NE(result.out.find(option), std::string::npos) << "--help lacks " << option;
  EXPECT_TRUE(fs::is_empty(work_));
}

TEST_F(CliTest, VerifyHelpExplainsEveryOption) {
  const Result result = Run({"verify", "--help"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const std::string& option : kVerifyOptions)
    EXPECT_NE(result.out.find(option), std::string::npos) << "verify --help lacks " << option;
  EXPECT_TRUE(fs::is_empty(work_));
}

TEST_F(CliTest, SolveHelpExplainsEveryOption) {
  const Result result = Run({"solve", "--help"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const std::string& option : kSolveOptions)
    EXPECT_NE(result.out.find(option), std::string::npos) << "solve --help lacks " << option;
  EXPECT_TRUE(fs::is_empty(work_));
}

TEST_F(CliTest, QuietSolveWritesSolutionAndTrajectory) {
  // The paper at N = 20 converges, but its replay dips into the stack before x = 0.9 (see
  // PaperSolveHitsTheStackExitsFourAndStillWrites): exit 4, with both files written whole.
  const Result result =
      Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals", std::to_string(kIntervals), "--out",
           Out(), "--quiet"});
  ASSERT_EQ(result.exit_code, kExitNotVerified) << result.err;
  EXPECT_EQ(result.out, "") << "--quiet printed something";

  const fs::path json_path = work_ / "out" / "solution.json";
  const fs::path csv_path = work_ / "out" / "trajectory.csv";
  ASSERT_TRUE(fs::is_regular_file(json_path));
  ASSERT_TRUE(fs::is_regular_file(csv_path));
  // Only the two documented files: no temporary left over from the atomic writes.
  EXPECT_EQ(std::distance(fs::directory_iterator(work_ / "out"), fs::directory_iterator()), 2);

  const Json solution = Json::parse(ReadFile(json_path));
  EXPECT_EQ(solution.at("status"), "converged");
  EXPECT_DOUBLE_EQ(solution.at("alpha").get<double>(), 0.5);
  const double objective = solution.at("objective").get<double>();
  const double final_time = solution.at("final_time").get<double>();
  const Json& energy = solution.at("energy");
  const double trolley = energy.at("trolley").get<double>();
  const double hoist = energy.at("hoist").get<double>();
  EXPECT_DOUBLE_EQ(energy.at("total").get<double>(), trolley + hoist);
  EXPECT_GT(final_time, 0.0);
  EXPECT_GT(trolley + hoist, 0.0);
  // The cost of issue 2: alpha * time + (1 - alpha) * energy.
  EXPECT_NEAR(objective, 0.5 * final_time + 0.5 * (trolley + hoist), 1e-6);
  EXPECT_TRUE(solution.at("iterations").is_number_integer());
  EXPECT_GT(solution.at("iterations").get<int>(), 0);
  ASSERT_TRUE(solution.at("timing").is_object());
  EXPECT_FALSE(solution.at("timing").empty());
  for (const auto& [key, seconds] : solution.at("timing").items()) {
    ASSERT_TRUE(seconds.is_number()) << key;
    EXPECT_GE(seconds.get<double>(), 0.0) << key;
  }
  // The scenario as used, with the command line's discretization in it.
  const Json& scenario = solution.at("scenario");
  EXPECT_EQ(scenario.at("name"), "paper");
  EXPECT_EQ(scenario.at("discretization").at("intervals"), kIntervals);
  EXPECT_DOUBLE_EQ(scenario.at("alpha").get<double>(), 0.5);

  const Json& trajectory = solution.at("trajectory");
  EXPECT_EQ(trajectory.at("columns").get<std::vector<std::string>>(), kColumns);
  const Json& rows = trajectory.at("rows");
  // Degree 1: N + 1 interval ends and one collocation point in each of the N intervals.
  ASSERT_EQ(rows.size(), 2u * kIntervals + 1);
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), kColumns.size()) << "row " << i;
    if (i > 0) {
      EXPECT_GT(rows[i][0].get<double>(), rows[i - 1][0].get<double>()) << "row " << i;
    }
  }
  EXPECT_DOUBLE_EQ(rows.front()[0].get<double>(), 0.0);  // x_p from start.x ...
  EXPECT_DOUBLE_EQ(rows.back()[0].get<double>(), 1.0);   // ... to end.x
  EXPECT_NEAR(rows.back()[1].get<double>(), final_time, 1e-9);  // t at the end

  const std::vector<std::string> lines = SplitLines(ReadFile(csv_path));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), Join(kColumns, ","));
  ASSERT_EQ(lines.size() - 1, rows.size());
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = SplitFields(lines[i]);
    ASSERT_EQ(fields.size(), kColumns.size()) << "csv line " << i + 1;
    // Both files hold the same trajectory.
    for (size_t c = 0; c < fields.size(); ++c)
      EXPECT_DOUBLE_EQ(std::stod(fields[c]), rows[i - 1][c].get<double>())
          << "csv line " << i + 1 << ", column " << kColumns[c];
  }
}

TEST_F(CliTest, SolvePrintsSummaryWithObjectiveAndFinalTime) {
  // Exit 4: the paper at N = 20 is not verified (the replay hits a stack), as tested below.
  const Result result =
      Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals", std::to_string(kIntervals), "--out",
           Out()});
  ASSERT_EQ(result.exit_code, kExitNotVerified) << result.err;
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  // The printed numbers are those of the file, to the digits shown.
  EXPECT_NEAR(NumberAfter(result.out, "objective"), solution.at("objective").get<double>(), 1e-5)
      << result.out;
  EXPECT_NEAR(NumberAfter(result.out, "final time"), solution.at("final_time").get<double>(),
              1e-3)
      << result.out;
  // The verification report, in mm, is that of the file, in m.
  const Json& verification = solution.at("verification");
  EXPECT_NE(result.out.find("NOT verified"), std::string::npos) << result.out;
  // The drive replay first (it decides), then the open-loop one.
  const Json& drive = verification.at("drive_replay");
  EXPECT_NEAR(NumberAfter(result.out, "drive replay.*steps, clearance"),
              1e3 * drive.at("clearance").at("min").get<double>(), 0.01)
      << result.out;
  EXPECT_NEAR(NumberAfter(result.out, "end error\\s+x_p"),
              1e3 * drive.at("end_error").at("position").get<double>(), 0.01)
      << result.out;
  EXPECT_NEAR(NumberAfter(result.out, "open-loop replay.*steps, clearance"),
              1e3 * verification.at("replay_clearance").at("min").get<double>(), 0.01)
      << result.out;
  EXPECT_NEAR(NumberAfter(result.out.substr(result.out.find("open-loop replay")),
                          "end error\\s+x_p"),
              1e3 * verification.at("end_error").at("position").get<double>(), 0.01)
      << result.out;
}

TEST_F(CliTest, ScenarioFileWithItsOwnAlpha) {
  Json scenario = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  scenario["alpha"] = 0.8;
  // Naming the single phase brings its degree 1 with it (the rows below count on it).
  scenario["discretization"] = {{"phases", "spatial"}, {"intervals", kIntervals}};
  const fs::path file = root_ / "faster.json";
  WriteFile(file, scenario.dump(2));

  // Only alpha matters here, so the exit code should not depend on the replay.
  const Result result = Run({"solve", "--no-figures", file.string(), "--out", Out(), "--quiet",
                             "--no-verify"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  EXPECT_EQ(solution.at("status"), "converged");
  EXPECT_DOUBLE_EQ(solution.at("alpha").get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(solution.at("scenario").at("alpha").get<double>(), 0.8);
  EXPECT_EQ(solution.at("trajectory").at("rows").size(), 2u * kIntervals + 1);
}

TEST_F(CliTest, AlphaOptionOverridesTheScenarioFile) {
  Json scenario = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  scenario["alpha"] = 0.8;
  const fs::path file = root_ / "faster.json";
  WriteFile(file, scenario.dump(2));

  const Result result = Run({"solve", "--no-figures", file.string(), "--alpha", "0.3",
                             "--phases", "spatial", "--intervals", std::to_string(kIntervals), "--out", Out(), "--quiet",
                             "--no-verify"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  EXPECT_DOUBLE_EQ(solution.at("alpha").get<double>(), 0.3);
  EXPECT_EQ(solution.at("scenario").at("discretization").at("intervals"), kIntervals);
}

TEST_F(CliTest, GradedGridFromTheCommandLineIsWrittenAndReadsBack) {
  const Result result = Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals",
                             std::to_string(kIntervals), "--grid", "graded", "--grading", "0.75",
                             "--out", Out()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("graded grid (grading 0.75)"), std::string::npos) << result.out;
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  const Json& discretization = solution.at("scenario").at("discretization");
  EXPECT_EQ(discretization.at("grid"), "graded");
  EXPECT_DOUBLE_EQ(discretization.at("grading").get<double>(), 0.75);
  // The trajectory lies on the graded grid: its first interval is shorter than 1 / N.
  const Json& rows = solution.at("trajectory").at("rows");
  ASSERT_GE(rows.size(), 3u);
  EXPECT_LT(rows[2][0].get<double>(), 0.5 / kIntervals);  // degree 1: rows 0, 2 are grid points

  // The written scenario is a scenario file that solves again, to the same optimum.
  const fs::path file = root_ / "again.json";
  WriteFile(file, solution.at("scenario").dump(2));
  const std::string again = (root_ / "again").string();
  ASSERT_EQ(Run({"solve", "--no-figures", file.string(), "--out", again, "--quiet"}).exit_code, 0);
  const Json resolved = Json::parse(ReadFile(fs::path(again) / "solution.json"));
  EXPECT_NEAR(resolved.at("objective").get<double>(), solution.at("objective").get<double>(),
              1e-9);
}

TEST_F(CliTest, NonexistentScenarioFile) {
  const std::string missing = (root_ / "no_such_scenario.json").string();
  ExpectBadInput(Run({"solve", missing, "--out", Out()}), {"no_such_scenario.json"}, work_);
}

TEST_F(CliTest, InvalidJsonNamesLineAndColumn) {
  const fs::path file = root_ / "broken.json";
  WriteFile(file, "{\"name\": \"broken\",\n  \"crane\": }\n");  // the '}' is line 2, column 12
  ExpectBadInput(Run({"solve", file.string(), "--out", Out()}),
                 {"broken.json", "line 2", "column 12"}, work_);
}

TEST_F(CliTest, UnknownScenarioField) {
  Json scenario = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  scenario["colour"] = "blue";
  const fs::path file = root_ / "typo.json";
  WriteFile(file, scenario.dump(2));
  ExpectBadInput(Run({"solve", file.string(), "--out", Out()}), {"colour", "unknown"},
                 work_);
}

// Command-line input that must be refused before any solve.
struct BadArguments {
  const char* label;
  std::vector<std::string> args;      // after `stsopt`; "OUT" stands for the --out folder
  std::vector<std::string> mentions;  // what stderr must name; '|' separates alternatives
};

// gtest would otherwise print the parameter as raw bytes when a case fails.
void PrintTo(const BadArguments& bad, std::ostream* out) {
  *out << bad.label << ": stsopt";
  for (const std::string& arg : bad.args) *out << " " << arg;
}

class CliBadArguments : public CliTest, public ::testing::WithParamInterface<BadArguments> {};

TEST_P(CliBadArguments, ExitTwoNameTheCulpritWriteNothing) {
  std::vector<std::string> args = GetParam().args;
  for (std::string& arg : args)
    if (arg == "OUT") arg = Out();
  ExpectBadInput(Run(args), GetParam().mentions, work_);
}

const BadArguments kBadArguments[] = {
    // At alpha = 0 there is no optimum, and the message has to say why, not just "range".
    {"AlphaZero", {"solve", "paper", "--alpha", "0", "--out", "OUT"}, {"alpha", "optimum"}},
    {"AlphaAboveOne", {"solve", "paper", "--alpha", "1.5", "--out", "OUT"}, {"alpha", "1.5"}},
    {"AlphaNotANumber", {"solve", "paper", "--alpha", "abc", "--out", "OUT"}, {"alpha", "abc"}},
    {"OneInterval", {"solve", "paper", "--phases", "spatial", "--intervals", "1", "--out", "OUT"}, {"intervals"}},
    {"DegreeSix", {"solve", "paper", "--degree", "6", "--out", "OUT"}, {"degree", "6"}},
    // Once a silent hang while a transcription of 10^8 intervals was built: now the bound.
    {"HundredMillionIntervals",
     {"solve", "paper", "--phases", "spatial", "--intervals", "100000000", "--out", "OUT"},
     {"discretization.intervals: must be in 2..5000 (got 100000000)"}},
    {"HundredMillionIntervalsInASweep",
     {"pareto", "paper", "--phases", "spatial", "--intervals", "100000000", "--out", "OUT"},
     {"discretization.intervals", "2..5000"}},
    {"TooManyStacks",
     {"solve", std::string(STSOPT_SOURCE_DIR) +
                   "/tests/data/fuzz-regressions/scenario/stacks-five-hundred-one.json",
      "--out", "OUT"},
     {"stacks: at most 500 stacks"}},
    {"AuxDegreeFour",
     {"solve", "paper", "--aux-degree", "4", "--out", "OUT"},
     {"aux_degree|aux-degree", "4"}},
    {"GridUnknown", {"solve", "paper", "--grid", "cosine", "--out", "OUT"}, {"grid", "cosine"}},
    {"GradingAboveOne",
     {"solve", "paper", "--grid", "graded", "--grading", "1.5", "--out", "OUT"},
     {"grading", "1.5"}},
    {"GradingWithoutGradedGrid",
     {"solve", "paper", "--grading", "0.5", "--out", "OUT"},
     {"--grading", "--grid graded"}},
    {"PhasesUnknown", {"solve", "paper", "--phases", "three", "--out", "OUT"},
     {"discretization.phases", "three"}},
    {"TimeIntervalsWithTheSpatialPhase",
     {"pareto", "paper", "--phases", "spatial", "--time-intervals", "6", "--out", "OUT"},
     {"--time-intervals", "timed_ends"}},
    {"TimeIntervalsZero", {"solve", "paper", "--time-intervals", "0", "--out", "OUT"},
     {"discretization.time_intervals", "got 0"}},
    {"TimedEndsOnTooFewIntervals", {"solve", "paper", "--intervals", "10", "--out", "OUT"},
     {"discretization: the end depth 0.3", "\"phases\": \"spatial\""}},
    {"PrintLevelThirteen",
     {"solve", "paper", "--print-level", "13", "--out", "OUT"},
     {"print_level|print-level", "13"}},
    {"IpoptOptionWithoutEquals",
     {"solve", "paper", "--phases", "spatial", "--intervals", "20", "--ipopt-option", "max_iter", "--out", "OUT"},
     {"--ipopt-option", "max_iter"}},
    {"IpoptOptionUnknown",
     {"solve", "paper", "--phases", "spatial", "--intervals", "20", "--ipopt-option", "no_such_option=1", "--out", "OUT"},
     {"no_such_option"}},
    {"IpoptOptionBadValue",
     {"solve", "paper", "--phases", "spatial", "--intervals", "20", "--ipopt-option", "max_iter=abc", "--out", "OUT"},
     {"max_iter", "abc"}},
    {"UnknownSolveFlag", {"solve", "paper", "--bogus", "--out", "OUT"}, {"--bogus"}},
    {"UnknownTopLevelFlag", {"--bogus"}, {"--bogus"}},
    {"NoSubcommand", {}, {"command"}},
    {"UnknownSubcommand", {"optimise", "paper"}, {"optimise"}},
    {"NoScenario", {"solve", "--out", "OUT"}, {"scenario"}},
    {"NegativeTimeLimit", {"solve", "paper", "--time-limit", "-1", "--out", "OUT"},
     {"--time-limit", "-1"}},
    {"TimeLimitNotANumber", {"pareto", "paper", "--time-limit", "soon", "--out", "OUT"},
     {"--time-limit", "soon"}},
};

INSTANTIATE_TEST_SUITE_P(Cli, CliBadArguments, ::testing::ValuesIn(kBadArguments),
                         [](const ::testing::TestParamInfo<BadArguments>& info) {
                           return std::string(info.param.label);
                         });

// The default is timed ends; the paper's own single phase is one option away and gives the
// paper's optimum (issue 9), with its N 100 and degree 1 brought by the phase kind.
TEST_F(CliTest, PhasesSpatialIsThePapersOwnSetting) {
  ASSERT_EQ(Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--no-verify", "--quiet",
                 "--out", Out()})
                .exit_code,
            kExitSolved);
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  const Json& d = solution.at("scenario").at("discretization");
  EXPECT_EQ(d.at("phases"), "spatial");
  EXPECT_EQ(d.at("intervals"), 100);
  EXPECT_EQ(d.at("degree"), 1);
  EXPECT_NEAR(solution.at("objective").get<double>(), 1.4738862, 1e-6);
}

TEST_F(CliTest, IterationLimitExitsThreeAndWritesNoSolution) {
  const Result result = Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals",
                             std::to_string(kIntervals), "--ipopt-option", "max_iter=2", "--out",
                             Out()});
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("Maximum_Iterations_Exceeded"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("diagnosis"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(work_ / "out" / "solution.json"));
  EXPECT_FALSE(fs::exists(work_ / "out" / "trajectory.csv"));
  // Nothing that could be mistaken for a result, anywhere (an empty folder would be harmless).
  EXPECT_EQ(FilesWritten(), std::vector<std::string>{});
}

// A budget that the set-up alone uses up: IPOPT stops at its first iteration and nothing that
// could pass for a result is written.
TEST_F(CliTest, TimeLimitExitsThreeAndWritesNoSolution) {
  const Result result = Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals",
                             std::to_string(kIntervals), "--time-limit", "1e-6", "--out", Out()});
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("time_limit"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("time limit of 1e-06 s"), std::string::npos) << result.err;
  EXPECT_EQ(FilesWritten(), std::vector<std::string>{});
}

// ---------------------------------------------------------------------------------------------
// Verification: `solve` replays every solution in the time domain, `verify DIR` replays a
// written one.

// Every number in `actual` agrees with `expected` to a relative 1e-12, every other value is
// equal, and both have the same fields.
void ExpectSameNumbers(const Json& actual, const Json& expected, const std::string& path) {
  if (expected.is_number() && actual.is_number()) {
    const double a = actual.get<double>(), e = expected.get<double>();
    EXPECT_NEAR(a, e, 1e-12 * std::max(1.0, std::fabs(e))) << path;
  } else if (expected.is_object() && actual.is_object()) {
    EXPECT_EQ(actual.size(), expected.size()) << path;
    for (const auto& [key, value] : expected.items()) {
      if (!actual.contains(key)) {
        ADD_FAILURE() << path << "." << key << " is missing";
        continue;
      }
      ExpectSameNumbers(actual.at(key), value, path + "." + key);
    }
  } else {
    EXPECT_EQ(actual, expected) << path;
  }
}

// The paper's crane and limits without any stack: nothing for the replay to hit.
fs::path WriteStacklessScenario(const fs::path& folder) {
  Json scenario = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  scenario["name"] = "stackless";
  scenario["stacks"] = Json::array();
  scenario["discretization"] = {{"phases", "spatial"}, {"intervals", kIntervals}};
  const fs::path file = folder / "stackless.json";
  WriteFile(file, scenario.dump(2));
  return file;
}

TEST_F(CliTest, PaperSolveHitsTheStackExitsFourAndStillWrites) {
  // The paper's uniform grid at N = 20 converges, but its piecewise-constant inputs, replayed
  // in time, carry the payload about 4 cm into the stack just before x = 0.9 (at N = 100 it
  // is 13 mm, issue 4's independent check).
  const Result result =
      Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals", std::to_string(kIntervals), "--out",
           Out()});
  ASSERT_EQ(result.exit_code, kExitNotVerified) << result.err;
  EXPECT_NE(result.err.find("NOT verified"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("hits a stack"), std::string::npos) << result.err;
  EXPECT_NE(result.out.find("NOT verified"), std::string::npos) << result.out;
  // Converged, so written, and the file says what the replay found.
  EXPECT_EQ(FilesWritten(), (std::vector<std::string>{"out/solution.json", "out/trajectory.csv"}));
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  EXPECT_EQ(solution.at("status"), "converged");
  const Json& v = solution.at("verification");
  EXPECT_EQ(v.at("verified"), false);
  EXPECT_EQ(v.at("replayed"), true);
  EXPECT_EQ(v.at("hits_stack"), true);
  EXPECT_NE(v.at("reason").get<std::string>().find("hits a stack"), std::string::npos) << v;
  const double clearance = v.at("replay_clearance").at("min").get<double>();
  EXPECT_LT(clearance, -0.01);
  EXPECT_GT(v.at("replay_clearance").at("x").get<double>(), 0.85);
  EXPECT_LE(v.at("replay_clearance").at("x").get<double>(), 0.9 + 1e-9);
  // The collocation solution itself keeps clear: it is the replay that does not.
  EXPECT_GE(v.at("polynomial_clearance").at("min").get<double>(), -1e-6);
  EXPECT_NEAR(v.at("final_time").get<double>(), solution.at("final_time").get<double>(), 1e-12);
  EXPECT_DOUBLE_EQ(v.at("energy").at("epigraph").get<double>(),
                   solution.at("energy").at("total").get<double>());
  for (const char* field : {"position", "speed", "depth", "depth_rate", "rope", "rope_rate",
                            "sway", "sway_rate"})
    EXPECT_TRUE(v.at("end_error").at(field).is_number()) << field;
  EXPECT_EQ(v.at("collocation_defect").at("by_state").size(), 10u);
}

TEST_F(CliTest, SolveThatClearsEveryStackIsVerifiedAndExitsZero) {
  const fs::path scenario = WriteStacklessScenario(root_);
  const Result result = Run({"solve", "--no-figures", scenario.string(), "--out", Out()});
  ASSERT_EQ(result.exit_code, kExitSolved) << result.err;
  EXPECT_EQ(result.err, "");
  const Json v = Json::parse(ReadFile(work_ / "out" / "solution.json")).at("verification");
  EXPECT_EQ(v.at("verified"), true);
  EXPECT_EQ(v.at("hits_stack"), false);
  EXPECT_EQ(v.at("reason"), "");
  EXPECT_GT(v.at("replay_clearance").at("min").get<double>(), 0.0);
  EXPECT_NE(result.out.find("Verification        verified"), std::string::npos) << result.out;
}

TEST_F(CliTest, NoVerifySkipsTheReplayAndWritesANullVerification) {
  // The same solve as above that exits 4; without the replay nothing can say so.
  const Result result = Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals",
                             std::to_string(kIntervals), "--out", Out(), "--no-verify"});
  ASSERT_EQ(result.exit_code, kExitSolved) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_NE(result.out.find("skipped (--no-verify)"), std::string::npos) << result.out;
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  ASSERT_TRUE(solution.contains("verification"));
  EXPECT_TRUE(solution.at("verification").is_null()) << solution.at("verification");
}

TEST_F(CliTest, VerifyReproducesTheNumbersTheSolveWrote) {
  ASSERT_EQ(Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals", std::to_string(kIntervals),
                 "--out", Out(), "--quiet"}).exit_code,
            kExitNotVerified);
  const fs::path json_path = work_ / "out" / "solution.json";
  const std::string written = ReadFile(json_path);

  // Without --write the folder is only read.
  const Result check = Run({"verify", Out()});
  EXPECT_EQ(check.exit_code, kExitNotVerified) << check.err;
  EXPECT_NE(check.err.find("NOT verified"), std::string::npos) << check.err;
  EXPECT_NE(check.out.find("NOT verified"), std::string::npos) << check.out;
  EXPECT_EQ(ReadFile(json_path), written);

  const Result rewrite = Run({"verify", Out(), "--write", "--quiet"});
  EXPECT_EQ(rewrite.exit_code, kExitNotVerified) << rewrite.err;
  EXPECT_EQ(rewrite.out, "");
  Json before = Json::parse(written), after = Json::parse(ReadFile(json_path));
  ExpectSameNumbers(after.at("verification"), before.at("verification"), "verification");
  // And nothing else in the file changed.
  before.erase("verification");
  after.erase("verification");
  EXPECT_EQ(after, before);
  EXPECT_EQ(FilesWritten(), (std::vector<std::string>{"out/solution.json", "out/trajectory.csv"}));
}

// A solution written before the phase column (issue 9; tests/data/solution-before-phase-column
// is the previous release's `solve paper --intervals 16`, verified there) still verifies, and
// --write leaves a matching pair in today's format, every row in the spatial phase.
TEST_F(CliTest, VerifyReadsASolutionFromBeforeThePhaseColumn) {
  const fs::path old_files = STSOPT_SOURCE_DIR "/tests/data/solution-before-phase-column";
  fs::create_directory(Out());
  for (const char* name : {"solution.json", "trajectory.csv"})
    fs::copy_file(old_files / name, fs::path(Out()) / name);
  const Result check = Run({"verify", Out()});
  EXPECT_EQ(check.exit_code, kExitSolved) << check.err;
  EXPECT_NE(check.out.find("verified"), std::string::npos) << check.out;

  const Result rewrite = Run({"verify", Out(), "--write", "--quiet"});
  ASSERT_EQ(rewrite.exit_code, kExitSolved) << rewrite.err;
  const Json columns = Json::parse(ReadFile(fs::path(Out()) / "solution.json"))
                           .at("trajectory").at("columns");
  const size_t phase = 21;  // the column after P_grid, before the store's
  EXPECT_EQ(columns[phase], "phase");
  const std::vector<std::string> lines = SplitLines(ReadFile(fs::path(Out()) / "trajectory.csv"));
  ASSERT_GT(lines.size(), 2u);
  const std::vector<std::string> header = SplitFields(lines[0]);
  EXPECT_EQ(header[phase], "phase");
  for (size_t i = 1; i < lines.size(); ++i)
    EXPECT_EQ(std::stod(SplitFields(lines[i])[phase]), 1.0) << lines[i];
  // The digest in the new solution.json is that of the new trajectory.csv.
  EXPECT_EQ(Run({"verify", Out(), "--quiet"}).exit_code, kExitSolved);
}

TEST_F(CliTest, VerifyWriteAddsTheVerificationToANoVerifySolve) {
  const fs::path scenario = WriteStacklessScenario(root_);
  ASSERT_EQ(Run({"solve", "--no-figures", scenario.string(), "--out", Out(), "--quiet",
                 "--no-verify"}).exit_code,
            kExitSolved);
  const fs::path json_path = work_ / "out" / "solution.json";
  ASSERT_TRUE(Json::parse(ReadFile(json_path)).at("verification").is_null());

  const Result result = Run({"verify", Out(), "--write"});
  ASSERT_EQ(result.exit_code, kExitSolved) << result.err;
  EXPECT_NE(result.out.find("verified"), std::string::npos) << result.out;
  const Json v = Json::parse(ReadFile(json_path)).at("verification");
  EXPECT_EQ(v.at("verified"), true);
  EXPECT_NEAR(NumberAfter(result.out, "drive replay.*steps, clearance"),
              1e3 * v.at("drive_replay").at("clearance").at("min").get<double>(), 0.01)
      << result.out;
  EXPECT_EQ(FilesWritten(), (std::vector<std::string>{"out/solution.json", "out/trajectory.csv"}));
}

TEST_F(CliTest, VerifyRefusesABadSolutionFileNamingTheField) {
  ASSERT_EQ(Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals", "10", "--out", Out(), "--quiet",
                 "--no-verify"})
                .exit_code,
            kExitSolved);
  const fs::path json_path = work_ / "out" / "solution.json";
  const std::string good = ReadFile(json_path);

  struct Case {
    const char* label;
    std::string text;
    std::vector<std::string> mentions;
  };
  Json no_x = Json::parse(good);
  no_x.at("nlp_solution").erase("x");
  Json short_x = Json::parse(good);
  short_x.at("nlp_solution").at("x").erase(0);
  Json invalid_scenario = Json::parse(good);
  invalid_scenario.at("scenario").at("limits").at("sway_angle") = -0.1;
  const Case cases[] = {
      {"malformed", good.substr(0, good.size() / 2), {"solution.json", "invalid JSON", "line"}},
      {"missing x", no_x.dump(), {"solution.json", "nlp_solution.x", "missing"}},
      {"short x", short_x.dump(), {"nlp_solution.x", "variables"}},
      {"invalid scenario", invalid_scenario.dump(), {"scenario", "limits.sway_angle"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    WriteFile(json_path, c.text);
    const Result result = Run({"verify", Out(), "--write"});
    EXPECT_EQ(result.exit_code, kExitBadInput) << result.err;
    EXPECT_EQ(result.out, "");
    for (const std::string& mention : c.mentions)
      EXPECT_NE(result.err.find(mention), std::string::npos) << mention << ": " << result.err;
    EXPECT_EQ(ReadFile(json_path), c.text) << "--write touched a file it could not read";
  }
  fs::remove(json_path);
  const Result missing = Run({"verify", Out()});
  EXPECT_EQ(missing.exit_code, kExitBadInput);
  EXPECT_NE(missing.err.find("solution.json"), std::string::npos) << missing.err;
  EXPECT_EQ(Run({"verify"}).exit_code, kExitBadInput);
}

TEST_F(CliTest, VerifyOfASolutionThatCannotBeReplayedExitsFour) {
  // Made by hand: a solved folder whose second switch time is moved before the first, so the
  // inputs cannot be replayed. It reads fine (its trajectory is rebuilt to match), and must not
  // pass for verified.
  ASSERT_EQ(Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals", "10", "--out", Out(), "--quiet",
                 "--no-verify"})
                .exit_code,
            kExitSolved);
  stsopt::Solution solution;
  std::string error;
  ASSERT_TRUE(stsopt::ReadSolution(Out(), &solution, &error)) << error;
  const stsopt::transcription::CollocationProblem problem(solution.scenario);
  const auto& layout = problem.layout();
  solution.iterate.x[layout.state(layout.node(1, 0), stsopt::model::kTime)] = -1.0;
  solution.trajectory = stsopt::transcription::TrajectoryOf(problem, solution.iterate.x.data());
  ASSERT_TRUE(stsopt::WriteSolution(Out(), solution, &error)) << error;

  const Result result = Run({"verify", Out(), "--write"});
  EXPECT_EQ(result.exit_code, kExitNotVerified) << result.err;
  EXPECT_NE(result.err.find("NOT verified"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("replay failed"), std::string::npos) << result.err;
  EXPECT_NE(result.out.find("not replayed"), std::string::npos) << result.out;
  const Json v = Json::parse(ReadFile(work_ / "out" / "solution.json")).at("verification");
  EXPECT_EQ(v.at("verified"), false);
  EXPECT_EQ(v.at("replayed"), false);
  EXPECT_EQ(v.at("hits_stack"), false);
  EXPECT_NE(v.at("reason").get<std::string>().find("replay failed"), std::string::npos) << v;
  // What only the replay can tell is null, not a zero that would read as perfect.
  for (const char* field : {"end_error", "replay_clearance", "bound_violation", "final_time"})
    EXPECT_TRUE(v.at(field).is_null()) << field << ": " << v.at(field);
  EXPECT_TRUE(v.at("energy").at("replay").is_null());
  EXPECT_TRUE(v.at("polynomial_clearance").at("min").is_number());
}

}  // namespace
