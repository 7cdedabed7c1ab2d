// The command line end to end: the real stsopt binary, its exit codes, messages and files.
#include <sys/wait.h>
#include <unistd.h>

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

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Issue 2's trajectory columns, spelled out here rather than taken from the library, so that a
// change of the library's table shows up as a failure.
const std::vector<std::string> kColumns = {
    "x_p", "t",   "dx_p", "y_p", "dy_p", "l",   "dl",  "theta",        "dtheta",   "E_T",
    "E_H", "F_T", "F_H",  "P_T", "P_H",  "z_T", "z_H", "stack_height", "clearance"};

const std::vector<std::string> kSolveOptions = {
    "--alpha", "--intervals",    "--degree", "--aux-degree",  "--grid",
    "--grading", "--out",        "--ipopt-option", "--quiet", "--print-level"};

constexpr int kIntervals = 20;  // small, so that every solve here takes a fraction of a second

struct Result {
  int exit_code = -1;  // -1: the process did not exit normally
  std::string out, err;
};

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Single quotes keep the shell from interpreting anything; a quote itself becomes '\''.
std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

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

// Each test gets a fresh folder: the binary runs in root/work (so that even a default output
// folder would land there and be seen), and its streams and the test's inputs go in root.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/stsopt_test_cli.XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    root_ = pattern;
    work_ = root_ / "work";
    fs::create_directory(work_);
  }

  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  Result Run(const std::vector<std::string>& args) const {
    std::string command = "cd " + Quote(work_.string()) + " && " + Quote(STSOPT_CLI);
    for (const std::string& arg : args) command += " " + Quote(arg);
    command += " >" + Quote((root_ / "stdout.txt").string()) + " 2>" +
               Quote((root_ / "stderr.txt").string()) + " </dev/null";
    Result result;
    const int status = std::system(command.c_str());
    if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    result.out = ReadFile(root_ / "stdout.txt");
    result.err = ReadFile(root_ / "stderr.txt");
    return result;
  }

  // Every file the binary left in its working folder, at any depth.
  std::vector<std::string> FilesWritten() const {
    std::vector<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(work_))
      if (!entry.is_directory()) files.push_back(entry.path().lexically_relative(work_).string());
    return files;
  }

  std::string Out() const { return (work_ / "out").string(); }

  fs::path root_, work_;
};

// Bad input: exit 2, each of `mentions` in the message (a mention may list alternatives
// separated by '|'), nothing on stdout, and nothing at all written, not even the --out folder.
void ExpectBadInput(const Result& result, const std::vector<std::string>& mentions,
                    const fs::path& work) {
  EXPECT_EQ(result.exit_code, 2) << "stderr: " << result.err;
  EXPECT_EQ(result.out, "");
  for (const std::string& mention : mentions) {
    bool found = false;
    std::istringstream alternatives(mention);
    for (std::string word; std::getline(alternatives, word, '|');)
      found = found || result.err.find(word) != std::string::npos;
    EXPECT_TRUE(found) << "stderr does not mention '" << mention << "': " << result.err;
  }
  EXPECT_TRUE(fs::is_empty(work)) << "something was written in " << work;
}

TEST_F(CliTest, TopLevelHelpExplainsEveryOption) {
  const Result result = Run({"--help"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("solve"), std::string::npos) << result.out;
  // The help is the place where a user learns the exit codes.
  EXPECT_NE(result.out.find("Exit codes"), std::string::npos) << result.out;
  for (const std::string& option : kSolveOptions)
    EXPECT_NE(result.out.find(option), std::string::npos) << "--help lacks " << option;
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
  const Result result =
      Run({"solve", "paper", "--intervals", std::to_string(kIntervals), "--out", Out(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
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
  const Result result =
      Run({"solve", "paper", "--intervals", std::to_string(kIntervals), "--out", Out()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  // The printed numbers are those of the file, to the digits shown.
  EXPECT_NEAR(NumberAfter(result.out, "objective"), solution.at("objective").get<double>(), 1e-5)
      << result.out;
  EXPECT_NEAR(NumberAfter(result.out, "final time"), solution.at("final_time").get<double>(),
              1e-3)
      << result.out;
}

TEST_F(CliTest, ScenarioFileWithItsOwnAlpha) {
  Json scenario = Json::parse(ReadFile(fs::path(STSOPT_SOURCE_DIR) / "scenarios" / "paper.json"));
  scenario["alpha"] = 0.8;
  scenario["discretization"]["intervals"] = kIntervals;
  const fs::path file = root_ / "faster.json";
  WriteFile(file, scenario.dump(2));

  const Result result = Run({"solve", file.string(), "--out", Out(), "--quiet"});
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

  const Result result = Run({"solve", file.string(), "--alpha", "0.3", "--intervals",
                             std::to_string(kIntervals), "--out", Out(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  EXPECT_DOUBLE_EQ(solution.at("alpha").get<double>(), 0.3);
  EXPECT_EQ(solution.at("scenario").at("discretization").at("intervals"), kIntervals);
}

TEST_F(CliTest, GradedGridFromTheCommandLineIsWrittenAndReadsBack) {
  const Result result = Run({"solve", "paper", "--intervals", std::to_string(kIntervals), "--grid",
                             "graded", "--grading", "0.75", "--out", Out()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("graded (grading 0.75) grid"), std::string::npos) << result.out;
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
  ASSERT_EQ(Run({"solve", file.string(), "--out", again, "--quiet"}).exit_code, 0);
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
    {"OneInterval", {"solve", "paper", "--intervals", "1", "--out", "OUT"}, {"intervals"}},
    {"DegreeSix", {"solve", "paper", "--degree", "6", "--out", "OUT"}, {"degree", "6"}},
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
    {"PrintLevelThirteen",
     {"solve", "paper", "--print-level", "13", "--out", "OUT"},
     {"print_level|print-level", "13"}},
    {"IpoptOptionWithoutEquals",
     {"solve", "paper", "--intervals", "20", "--ipopt-option", "max_iter", "--out", "OUT"},
     {"--ipopt-option", "max_iter"}},
    {"IpoptOptionUnknown",
     {"solve", "paper", "--intervals", "20", "--ipopt-option", "no_such_option=1", "--out", "OUT"},
     {"no_such_option"}},
    {"IpoptOptionBadValue",
     {"solve", "paper", "--intervals", "20", "--ipopt-option", "max_iter=abc", "--out", "OUT"},
     {"max_iter", "abc"}},
    {"UnknownSolveFlag", {"solve", "paper", "--bogus", "--out", "OUT"}, {"--bogus"}},
    {"UnknownTopLevelFlag", {"--bogus"}, {"--bogus"}},
    {"NoSubcommand", {}, {"command"}},
    {"UnknownSubcommand", {"optimise", "paper"}, {"optimise"}},
    {"NoScenario", {"solve", "--out", "OUT"}, {"scenario"}},
};

INSTANTIATE_TEST_SUITE_P(Cli, CliBadArguments, ::testing::ValuesIn(kBadArguments),
                         [](const ::testing::TestParamInfo<BadArguments>& info) {
                           return std::string(info.param.label);
                         });

TEST_F(CliTest, IterationLimitExitsThreeAndWritesNoSolution) {
  const Result result = Run({"solve", "paper", "--intervals", std::to_string(kIntervals),
                             "--ipopt-option", "max_iter=2", "--out", Out()});
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("Maximum_Iterations_Exceeded"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("diagnosis"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(work_ / "out" / "solution.json"));
  EXPECT_FALSE(fs::exists(work_ / "out" / "trajectory.csv"));
  // Nothing that could be mistaken for a result, anywhere (an empty folder would be harmless).
  EXPECT_EQ(FilesWritten(), std::vector<std::string>{});
}

}  // namespace
