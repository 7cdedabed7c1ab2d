// What a NOT verified run tells its user to do next, and --clearance, the margin it suggests.
// The suggested commands are run here: the advice must be one that works.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace stsopt::testing {
namespace {

using Json = nlohmann::json;

constexpr int kExitSolved = 0;
constexpr int kExitNotVerified = 4;

// The commands the advice gives, "stsopt:   stsopt solve ..." lines, as argument lists
// without the leading "stsopt".
std::vector<std::vector<std::string>> SuggestedCommands(const std::string& err) {
  std::vector<std::vector<std::string>> commands;
  const std::string prefix = "stsopt:   stsopt ";
  for (const std::string& line : SplitLines(err)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::vector<std::string> words = SplitFields(line.substr(prefix.size()), ' ');
    commands.push_back(words);
  }
  return commands;
}

// The messages with their "stsopt: " line breaks taken out, as one text.
std::string Unwrapped(const std::string& err) {
  std::string text;
  for (const std::string& line : SplitLines(err))
    text += (text.empty() ? "" : " ") + (line.rfind("stsopt: ", 0) == 0 ? line.substr(8) : line);
  return text;
}

std::string Joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
  return text;
}

class NextStepsCli : public CliTest {};

// The paper's uniform grid at N = 20 replays 7.8 mm into the stack before x = 0.9. Both
// suggestions, a margin and a graded grid with a smaller one, are run and verified.
TEST_F(NextStepsCli, AStackHitSuggestsCommandsThatVerify) {
  const Result result = Run({"solve", "paper", "--phases", "spatial", "--intervals", "20", "--no-figures", "--out", "out"});
  ASSERT_EQ(result.exit_code, kExitNotVerified) << result.err;
  EXPECT_NE(result.err.find("next step"), std::string::npos) << result.err;
  const auto commands = SuggestedCommands(result.err);
  ASSERT_EQ(commands.size(), 2u) << result.err;
  EXPECT_EQ(Joined(commands[0]),
            "solve paper --out out --phases spatial --intervals 20 --degree 1 --grid uniform --clearance 0.02");
  EXPECT_EQ(Joined(commands[1]),
            "solve paper --out out --phases spatial --intervals 20 --degree 1 --grid graded --grading 1 --clearance 0.002");
  for (std::vector<std::string> command : commands) {
    command.push_back("--no-figures");
    const Result next = Run(command);
    EXPECT_EQ(next.exit_code, kExitSolved) << Joined(command) << "\n" << next.err;
  }
}

// A real crane at small N: megamax-load as one spatial phase (the paper's discretization, no
// lifts: the preset before its timed ends) at N 40 sets its 40 t box down 0.30 m into the stack
// at the end, where no margin reaches. The grid suggested is run and verified.
TEST_F(NextStepsCli, ARealCraneLandingInTheStackGetsAGridThatVerifies) {
  WriteSinglePhasePreset("megamax-load", root_ / "megamax-spatial.json");
  const Result result = Run(
      {"solve", "../megamax-spatial.json", "--phases", "spatial", "--intervals", "40", "--no-figures", "--out", "out"});
  ASSERT_EQ(result.exit_code, kExitNotVerified) << result.err;
  EXPECT_NE(Unwrapped(result.err).find("into the stack at the rest point"), std::string::npos)
      << result.err;
  const auto commands = SuggestedCommands(result.err);
  ASSERT_EQ(commands.size(), 1u) << result.err;
  EXPECT_EQ(Joined(commands[0]),
            "solve ../megamax-spatial.json --out out --phases spatial --intervals 100 --degree 1 --grid "
            "graded --grading 0.5");
  std::vector<std::string> command = commands[0];
  command.push_back("--no-figures");
  const Result next = Run(command);
  EXPECT_EQ(next.exit_code, kExitSolved) << next.err;
}

// The 40 t case as a new user writes it, without an `objective` block: at alpha 0.1
// and N 20 (measured: 112 iterations, 2 s) the optimum is a 2090 s move that holds 175 sway
// periods in one interval and claims -0.26 kWh where its drive replay gives -0.10 kWh. It is
// warned about before the solve and reported NOT verified as under-resolved, with the block.
TEST_F(NextStepsCli, AGamedPlanWithoutObjectiveScalesIsNotVerified) {
  const Result result = Run({"solve", STSOPT_SOURCE_DIR "/tests/data/real40t-unit.json",
                             "--alpha", "0.1", "--phases", "spatial", "--intervals", "20", "--no-figures", "--out",
                             "out"});
  ASSERT_EQ(result.exit_code, kExitNotVerified) << result.err;
  const std::string err = Unwrapped(result.err);
  const size_t warning = err.find("warning: real40t-unit has no `objective` block");
  ASSERT_NE(warning, std::string::npos) << result.err;
  EXPECT_LT(warning, err.find("NOT verified")) << result.err;  // before the solve
  EXPECT_NE(err.find("NOT verified: the plan is under-resolved"), std::string::npos)
      << result.err;
  EXPECT_NE(err.find("\"objective\": {\"time_scale\": 19, \"energy_scale\": 9.8e+06}"),
            std::string::npos) << result.err;
  const Json solution = Json::parse(ReadFile(work_ / "out" / "solution.json"));
  const Json& v = solution.at("verification");
  EXPECT_FALSE(v.at("verified").get<bool>());
  EXPECT_FALSE(v.at("resolution").at("resolved").get<bool>());
  EXPECT_GT(v.at("resolution").at("periods").get<double>(), 10.0);
}

// verify knows the scenario only from the file; a built-in one is named, with its alpha.
TEST_F(NextStepsCli, VerifySuggestsTheSolveToRunAgain) {
  ASSERT_EQ(Run({"solve", "paper", "--phases", "spatial", "--intervals", "20", "--no-figures", "--quiet", "--out", "out"})
                .exit_code,
            kExitNotVerified);
  const Result result = Run({"verify", "out", "--quiet"});
  ASSERT_EQ(result.exit_code, kExitNotVerified) << result.err;
  const auto commands = SuggestedCommands(result.err);
  ASSERT_FALSE(commands.empty()) << result.err;
  EXPECT_EQ(Joined(commands[0]),
            "solve paper --alpha 0.50 --phases spatial --intervals 20 --degree 1 --grid uniform "
            "--clearance 0.02");
}

TEST_F(NextStepsCli, ParetoSuggestsTheSweepToRunAgain) {
  const Result result = Run({"pareto", "paper", "--alphas", "0.5", "--phases", "spatial", "--intervals", "20", "--jobs",
                             "1", "--no-figures", "--quiet", "--out", "out"});
  ASSERT_EQ(result.exit_code, kExitNotVerified) << result.err;
  const auto commands = SuggestedCommands(result.err);
  ASSERT_FALSE(commands.empty()) << result.err;
  EXPECT_EQ(Joined(commands[0]),
            "pareto paper --alphas 0.5 --out out --phases spatial --intervals 20 --degree 1 --grid uniform --clearance 0.02");
}

// --clearance overrides limits.clearance, in the solution written and in the sweep's.
TEST_F(NextStepsCli, ClearanceOverridesTheScenariosMargin) {
  ASSERT_EQ(Run({"solve", "paper", "--phases", "spatial", "--intervals", "10", "--clearance", "0.002", "--no-verify",
                 "--no-figures", "--quiet", "--out", "solve"})
                .exit_code,
            kExitSolved);
  const Json solved = Json::parse(ReadFile(work_ / "solve" / "solution.json"));
  EXPECT_EQ(solved.at("scenario").at("limits").at("clearance").get<double>(), 0.002);
  ASSERT_EQ(Run({"pareto", "paper", "--alphas", "0.5", "--phases", "spatial", "--intervals", "10", "--clearance",
                 "0.003", "--jobs", "1", "--no-verify", "--no-figures", "--quiet", "--out",
                 "sweep"})
                .exit_code,
            kExitSolved);
  const Json swept = Json::parse(ReadFile(work_ / "sweep" / "alpha-0.50" / "solution.json"));
  EXPECT_EQ(swept.at("scenario").at("limits").at("clearance").get<double>(), 0.003);
}

TEST_F(NextStepsCli, ABadClearanceIsRefusedNamingTheOption) {
  for (const char* command : {"solve", "pareto"}) {
    SCOPED_TRACE(command);
    ExpectBadInput(Run({command, "paper", "--clearance", "-0.001", "--out", "out"}),
                   {"--clearance", ">= 0"}, work_);
    // 0.75 - 0.55 - 0.1 leaves less than min_depth 0.15 above the highest stack.
    ExpectBadInput(Run({command, "paper", "--clearance", "0.1", "--out", "out"}),
                   {"--clearance 0.1:", "no depth to pass over"}, work_);
  }
}

}  // namespace
}  // namespace stsopt::testing
