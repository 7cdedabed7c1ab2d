// The convergence study: every case solved and verified, the same in worker processes, its
// tables, and the epigraph's overestimate for constant against linear z.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "stsopt/convergence.h"
#include "stsopt/io.h"
#include "stsopt/scenario.h"

namespace stsopt {
namespace {

ConvergenceOptions SmallStudy() {
  ConvergenceOptions options;
  options.intervals = {10, 20};
  options.degrees = {1};
  options.aux_degrees = {0, 1};
  options.grids = {kUniformGrid};
  return options;
}

TEST(ConvergenceStudy, SolvesAndVerifiesEveryCaseInOrder) {
  int calls = 0;
  ConvergenceOptions options = SmallStudy();
  options.progress = [&](int done, int total) {
    EXPECT_EQ(done, ++calls);
    EXPECT_EQ(total, 4);
  };
  std::string error;
  const ConvergenceStudy study = RunConvergenceStudy(PaperScenario(kSpatialPhases), options, &error);
  ASSERT_EQ(study.cases.size(), 4u) << error;
  EXPECT_EQ(calls, 4);
  const int expected[][2] = {{0, 10}, {0, 20}, {1, 10}, {1, 20}};  // aux_degree, intervals
  for (size_t i = 0; i < 4; ++i) {
    const ConvergenceCase& c = study.cases[i];
    EXPECT_EQ(c.discretization.aux_degree, expected[i][0]);
    EXPECT_EQ(c.discretization.intervals, expected[i][1]);
    ASSERT_TRUE(c.converged()) << i;
    EXPECT_TRUE(c.verification.open_loop.replayed) << i;
    EXPECT_NEAR(c.objective, 0.5 * c.final_time + 0.5 * c.energy_estimate, 1e-9);
    // The quadrature along the collocation states never exceeds the epigraph's bound.
    EXPECT_LE(c.energy_true, c.energy_estimate * (1 + 1e-6) + 1e-9) << i;
    EXPECT_GE(c.overestimate_percent(), -1e-4) << i;
    EXPECT_GE(c.end_length_error(), std::fabs(c.verification.open_loop.end_depth_error));
    EXPECT_GE(c.end_speed_error(), std::fabs(c.verification.open_loop.end_speed_error));
  }
}

// The paper's argument for a linear z (its Fig. 3): a constant z must bound the power over the
// whole interval, a linear one follows it. Measured here rather than assumed: on the paper
// problem it holds at every N we tried (N 20..80, d 1 and 2, both grids: 11 of 11 pairs).
TEST(ConvergenceStudy, LinearZOverestimatesTheEnergyLessThanConstantZ) {
  const ConvergenceStudy study = RunConvergenceStudy(PaperScenario(kSpatialPhases), SmallStudy());
  ASSERT_EQ(study.cases.size(), 4u);
  for (int n = 0; n < 2; ++n) {
    const ConvergenceCase& constant = study.cases[n];
    const ConvergenceCase& linear = study.cases[2 + n];
    ASSERT_TRUE(constant.converged() && linear.converged());
    EXPECT_LT(linear.overestimate_percent(), constant.overestimate_percent())
        << "N " << linear.discretization.intervals;
  }
}

TEST(ConvergenceStudy, WorkerProcessesGiveTheSameNumbers) {
  ConvergenceOptions two = SmallStudy();
  two.jobs = 2;
  const ConvergenceStudy a = RunConvergenceStudy(PaperScenario(kSpatialPhases), SmallStudy());
  const ConvergenceStudy b = RunConvergenceStudy(PaperScenario(kSpatialPhases), two);
  ASSERT_EQ(a.cases.size(), b.cases.size());
  for (size_t i = 0; i < a.cases.size(); ++i) {
    EXPECT_EQ(a.cases[i].objective, b.cases[i].objective) << i;
    EXPECT_EQ(a.cases[i].energy_true, b.cases[i].energy_true) << i;
    EXPECT_EQ(a.cases[i].verification.open_loop.clearance,
              b.cases[i].verification.open_loop.clearance);
    EXPECT_EQ(a.cases[i].verification.open_loop.end_speed_error,
              b.cases[i].verification.open_loop.end_speed_error);
    EXPECT_EQ(a.cases[i].iterations, b.cases[i].iterations) << i;
  }
  // ... so the tables are the same, timing aside.
  std::string csv_a = ConvergenceToCsv(a), csv_b = ConvergenceToCsv(b);
  const auto drop_wall = [](const std::string& csv) {
    std::string out;
    for (const std::string& line : testing::SplitLines(csv)) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  EXPECT_EQ(drop_wall(csv_a), drop_wall(csv_b));
}

TEST(ConvergenceTables, OneRowPerCaseAndTheAnswers) {
  const ConvergenceStudy study = RunConvergenceStudy(PaperScenario(kSpatialPhases), SmallStudy());
  const std::vector<std::string> lines = testing::SplitLines(ConvergenceToCsv(study));
  ASSERT_EQ(lines.size(), 5u);
  const size_t columns = testing::SplitFields(lines[0]).size();
  EXPECT_EQ(columns, 26u);
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = testing::SplitFields(lines[i]);
    ASSERT_EQ(fields.size(), columns) << lines[i];
    EXPECT_EQ(fields[0], "uniform");
    EXPECT_EQ(fields[5], "converged");
    EXPECT_DOUBLE_EQ(std::stod(fields[6]), study.cases[i - 1].objective);
  }
  const std::string md = ConvergenceToMarkdown(study);
  EXPECT_NE(md.find("## How many intervals"), std::string::npos);
  EXPECT_NE(md.find("the linear z overestimates the energy less in 2"), std::string::npos) << md;
}

TEST(ConvergenceOptionsValidation, NamesTheField) {
  struct Case {
    void (*change)(ConvergenceOptions&);
    const char* field;
  };
  const Case cases[] = {
      {[](ConvergenceOptions& o) { o.alpha = 0; }, "alpha"},
      {[](ConvergenceOptions& o) { o.intervals.clear(); }, "intervals"},
      {[](ConvergenceOptions& o) { o.intervals = {10, 10}; }, "intervals"},
      {[](ConvergenceOptions& o) { o.degrees.clear(); }, "degrees"},
      {[](ConvergenceOptions& o) { o.aux_degrees = {1, 1}; }, "aux_degrees"},
      {[](ConvergenceOptions& o) { o.grids = {"cosine"}; }, "grids"},
      {[](ConvergenceOptions& o) { o.jobs = 0; }, "jobs"},
  };
  for (const Case& c : cases) {
    ConvergenceOptions options = SmallStudy();
    c.change(options);
    std::string error;
    EXPECT_FALSE(options.IsValid(&error)) << c.field;
    EXPECT_EQ(error.rfind(c.field, 0), 0u) << error;
  }
  // A discretization the scenario refuses stops the study before any solve.
  ConvergenceOptions options = SmallStudy();
  options.degrees = {9};
  std::string error;
  EXPECT_TRUE(RunConvergenceStudy(PaperScenario(kSpatialPhases), options, &error).cases.empty());
  EXPECT_NE(error.find("degree"), std::string::npos) << error;
}

// --- the command ---

class ConvergenceCli : public testing::CliTest {};

TEST_F(ConvergenceCli, WritesTablesAndFigure) {
  const testing::Result result =
      Run({"convergence", "paper", "--phases", "spatial", "--intervals", "10,20", "--degree", "1", "--aux-degree", "1",
           "--grid", "uniform,graded", "--jobs", "2", "--format", "png", "--out", Out()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const testing::fs::path out = Out();
  EXPECT_EQ(testing::SplitLines(testing::ReadFile(out / "convergence.csv")).size(), 5u);
  EXPECT_NE(testing::ReadFile(out / "convergence.md").find("| graded 0.5 | 20 | 1 | 1 |"),
            std::string::npos);
  const std::string png = testing::ReadFile(out / "convergence.png");
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(png.size(), 10000u);
  EXPECT_NE(result.out.find("How many intervals"), std::string::npos);
}

TEST_F(ConvergenceCli, BadArgumentsExitTwoAndWriteNothing) {
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"--intervals", "ten"}, {"--intervals", "not an integer"}},
      {{"--intervals", ""}, {"--intervals", "empty"}},
      {{"--degree", "1,,2"}, {"--degree", "empty"}},
      {{"--grid", "cosine"}, {"grids", "cosine"}},
      {{"--jobs", "0"}, {"jobs"}},
      {{"--alpha", "2"}, {"alpha"}},
      {{"--intervals", "1"}, {"intervals"}},
      {{"--format", "gif"}, {"--format:", "gif"}},
      {{"--max-iterations", "0"}, {"max_iterations"}},
  };
  for (const auto& [extra, mentions] : cases) {
    std::vector<std::string> args = {"convergence", "paper", "--out", Out()};
    args.insert(args.end(), extra.begin(), extra.end());
    testing::ExpectBadInput(Run(args), mentions, work_);
  }
}

}  // namespace
}  // namespace stsopt
