// How the command line reads what a user types (issue 16, item 7): option values that do not
// swallow the scenario, a suggestion for a mistyped option, verify on a file or a front, and
// help texts that do not promise defaults a scenario overrides.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"

namespace {

namespace fs = std::filesystem;
using stsopt::testing::CliTest;
using stsopt::testing::Result;

constexpr int kExitSolved = 0, kExitBadInput = 2, kExitNotConverged = 3, kExitNotVerified = 4;

class CliParsing : public CliTest {};

TEST_F(CliParsing, AnIpoptOptionBeforeTheScenarioTakesOneValue) {
  // Five iterations cannot solve the paper: the scenario was read, and the solve ran out.
  const Result result = Run({"solve", "--ipopt-option", "max_iter=5", "paper", "--phases", "spatial", "--intervals",
                             "20", "--out", Out()});
  EXPECT_EQ(result.exit_code, kExitNotConverged) << result.err;
  EXPECT_EQ(result.err.find("scenario is required"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("after 5 iterations"), std::string::npos) << result.err;
  // Repeated, each occurrence still counts.
  const Result twice = Run({"solve", "--ipopt-option", "max_iter=5", "--ipopt-option",
                            "tol=1e-6", "paper", "--phases", "spatial", "--intervals", "20", "--out", Out()});
  EXPECT_EQ(twice.exit_code, kExitNotConverged) << twice.err;
}

TEST_F(CliParsing, AMistypedOptionGetsItsLikelySpelling) {
  const Result result = Run({"solve", "paper", "--alpah", "0.5", "--out", Out()});
  EXPECT_EQ(result.exit_code, kExitBadInput);
  EXPECT_NE(result.err.find("solve: unknown option --alpah; did you mean --alpha?"),
            std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(Out()));
  // Per command: pareto knows --highlight, solve does not.
  const Result pareto = Run({"pareto", "paper", "--higlight", "0.5", "--out", Out()});
  EXPECT_EQ(pareto.exit_code, kExitBadInput);
  EXPECT_NE(pareto.err.find("did you mean --highlight?"), std::string::npos) << pareto.err;
  // Nothing close: no guess, CLI11's own message only.
  const Result far = Run({"solve", "paper", "--completely-different", "--out", Out()});
  EXPECT_EQ(far.exit_code, kExitBadInput);
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
  EXPECT_NE(far.err.find("--completely-different"), std::string::npos) << far.err;
}

TEST_F(CliParsing, VerifyTakesTheSolutionFileAndAParetoFolder) {
  const Result front = Run({"pareto", "paper", "--alphas", "0.3,0.5,0.7", "--highlight",
                            "0.3,0.7", "--phases", "spatial", "--intervals", "20", "--jobs", "1", "--no-figures",
                            "--out", Out(), "--quiet"});
  ASSERT_TRUE(front.exit_code == kExitSolved || front.exit_code == kExitNotVerified)
      << front.err;
  const std::string file = (fs::path(Out()) / "alpha-0.30" / "solution.json").string();
  const Result one = Run({"verify", file});
  EXPECT_TRUE(one.exit_code == kExitSolved || one.exit_code == kExitNotVerified) << one.err;
  EXPECT_NE(one.out.find("stsopt verify: " + file + ":"), std::string::npos) << one.out;
  // The folder of the front: each highlighted solution, in order, and nothing else.
  const Result all = Run({"verify", Out()});
  EXPECT_TRUE(all.exit_code == kExitSolved || all.exit_code == kExitNotVerified) << all.err;
  const size_t first = all.out.find("alpha-0.30/solution.json: paper, alpha 0.3,");
  const size_t second = all.out.find("alpha-0.70/solution.json: paper, alpha 0.7,");
  EXPECT_NE(first, std::string::npos) << all.out;
  EXPECT_NE(second, std::string::npos) << all.out;
  EXPECT_LT(first, second);
  EXPECT_EQ(all.out.find("alpha-0.50"), std::string::npos) << all.out;
  // A folder with neither: the missing solution.json is named, exit 2.
  fs::create_directories(fs::path(Out()) / "empty");
  const Result none = Run({"verify", (fs::path(Out()) / "empty").string()});
  EXPECT_EQ(none.exit_code, kExitBadInput);
  EXPECT_NE(none.err.find("empty/solution.json"), std::string::npos) << none.err;
}

TEST_F(CliParsing, DiscretizationHelpSaysTheScenarioDecides) {
  const Result help = Run({"solve", "--help"});
  EXPECT_EQ(help.exit_code, kExitSolved);
  EXPECT_EQ(help.out.find("default 100)"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("discretization.intervals, else 30 with timed_ends and 100 with"),
            std::string::npos)
      << help.out;
}

}  // namespace
