// The HTML report of a real sweep: the page's data carries pareto.csv's and trajectory.csv's
// numbers exactly, each saved solution is tied to its front point, and `pareto` writes the same
// page as `stsopt report` of its folder (unless --no-report).
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "stsopt/pareto.h"
#include "stsopt/report.h"

namespace stsopt::testing {
namespace {

using Json = nlohmann::json;

double Number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

class HtmlReportSweep : public CliTest {};

TEST_F(HtmlReportSweep, DataCarriesTheFilesNumbers) {
  ParetoOptions options;
  options.alphas = {0.3, 0.5, 0.7};
  options.highlight = {0.3, 0.7};
  std::string error;
  // A name that would end the page's data element were it not escaped.
  Scenario scenario = PaperScenario();
  scenario.name = "paper</script><script>alert(1)</script>";
  const ParetoFront front = SweepParetoFront(scenario, options, &error);
  ASSERT_EQ(front.converged_count(), 3) << error;
  const fs::path folder = work_ / "sweep";
  ASSERT_TRUE(WriteParetoResults(folder.string(), front, &error)) << error;

  std::string text;
  ASSERT_TRUE(HtmlReportData(folder.string(), &text, &error)) << error;
  const Json data = Json::parse(text);
  EXPECT_EQ(data["kind"], "pareto");
  EXPECT_EQ(data["title"], scenario.name);
  EXPECT_EQ(data["solutions"][0]["name"], scenario.name);
  // In the page: the template's own script elements end, no other; the data reads back whole.
  ASSERT_TRUE(WriteHtmlReport(folder.string(), (folder / kHtmlReportFile).string(), &error))
      << error;
  const std::string page = ReadFile(folder / kHtmlReportFile);
  EXPECT_EQ(page.find("<script>alert"), std::string::npos);
  const std::string open = "<script type=\"application/json\" id=\"stsopt-data\">";
  const size_t begin = page.find(open) + open.size();
  EXPECT_EQ(Json::parse(page.substr(begin, page.find("</script", begin) - begin)), data);
  EXPECT_EQ(data["units"]["energy"]["name"], "J");  // the lab-scale paper: J, W, N

  // Every row of pareto.csv is a point, its numbers read back bit for bit.
  const auto rows = ReadCsv(folder / "pareto.csv");
  const Json& points = data["front"]["points"];
  ASSERT_EQ(points.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(points[i]["alpha"].get<double>(), Number(rows[i].at("alpha")), 1e-12);
    EXPECT_EQ(points[i]["time_s"].get<double>(), Number(rows[i].at("final_time")));
    EXPECT_EQ(points[i]["energy_J"].get<double>(), Number(rows[i].at("energy_total")));
    EXPECT_EQ(points[i]["x"], points[i]["time_s"]);
    EXPECT_EQ(points[i]["y"], points[i]["energy_J"]);
  }
  // The highlighted alphas' points name their solutions; the middle one has none saved.
  ASSERT_EQ(data["solutions"].size(), 2u);
  EXPECT_EQ(points[0]["solution"], 0);
  EXPECT_TRUE(points[1]["solution"].is_null());
  EXPECT_EQ(points[2]["solution"], 1);

  for (size_t s = 0; s < 2; ++s) {
    const Json& solution = data["solutions"][s];
    const std::string directory = AlphaDirectoryName(options.highlight[s]);
    EXPECT_EQ(solution["directory"], directory);
    EXPECT_EQ(solution["final_time"].get<double>(), front.highlighted[s].final_time);
    ASSERT_TRUE(solution["verification"].is_object());
    EXPECT_EQ(solution["verification"]["verified"].get<bool>(), front.verifications[s].verified());
    EXPECT_TRUE(solution["verification"]["drive_replay"]["end_error"].contains("position"));
    // trajectory.csv, column by column, every value.
    const auto samples = ReadCsv(folder / directory / "trajectory.csv");
    const Json& trajectory = solution["trajectory"];
    ASSERT_EQ(trajectory["t"].size(), samples.size());
    ASSERT_EQ(trajectory.size(), samples.front().size());
    for (size_t k = 0; k < samples.size(); ++k)
      for (const auto& [column, value] : samples[k])
        ASSERT_EQ(trajectory[column][k].get<double>(), Number(value)) << column << " row " << k;
    // The scene: the paper's stacks as the scenario has them.
    EXPECT_EQ(solution["scene"]["stacks"].size(), PaperScenario().stacks.size());
    EXPECT_EQ(solution["scene"]["rail_height"].get<double>(), PaperScenario().rail_height);
  }

  // A saved solution's folder is a solve's: the same solution, no front.
  ASSERT_TRUE(HtmlReportData((folder / "alpha-0.70").string(), &text, &error)) << error;
  const Json alone = Json::parse(text);
  EXPECT_EQ(alone["kind"], "solve");
  EXPECT_TRUE(alone["front"].is_null());
  ASSERT_EQ(alone["solutions"].size(), 1u);
  EXPECT_EQ(alone["solutions"][0]["trajectory"], data["solutions"][1]["trajectory"]);
}

TEST_F(HtmlReportSweep, ParetoWritesTheReportOfItsFolderUnlessTold) {
  const Result with = Run({"pareto", "paper", "--alphas", "0.5", "--out", "with", "--no-figures"});
  ASSERT_EQ(with.exit_code, 0) << with.err;
  EXPECT_NE(with.out.find("report.html"), std::string::npos) << with.out;
  const Result again = Run({"report", "with", "--out", "again.html"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  // What the sweep wrote from its staging folder is what `report` makes of the folder.
  EXPECT_EQ(ReadFile(work_ / "with" / "report.html"), ReadFile(work_ / "again.html"));

  const Result without =
      Run({"pareto", "paper", "--alphas", "0.5", "--out", "without", "--no-figures", "--no-report"});
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_TRUE(fs::exists(work_ / "without" / "pareto.json"));
  EXPECT_FALSE(fs::exists(work_ / "without" / "report.html"));
  // A folder holding a report is still one pareto may replace.
  const Result replaced = Run({"pareto", "paper", "--alphas", "0.5", "--out", "with", "--no-figures"});
  EXPECT_EQ(replaced.exit_code, 0) << replaced.err;
}

}  // namespace
}  // namespace stsopt::testing
