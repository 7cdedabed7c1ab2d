// The HTML report without a solve: the page template and its escaping, a plan folder written
// by hand (its numbers into the page's data), what the page may not load, and bad folders
// refused by name. The sweep's numbers are checked in test_html_report_sweep.cpp, the page
// itself in a browser by tests/browser/.
#include <algorithm>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "report/html_page.h"
#include "stsopt/report.h"

namespace stsopt::testing {
namespace {

using Json = nlohmann::json;

size_t Count(const std::string& text, const std::string& part) {
  size_t count = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

// The text of <script type="application/json" id="stsopt-data">, as a browser would end it: at
// the first "</script" in any case.
std::string DataElement(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"stsopt-data\">";
  const size_t begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  if (begin == std::string::npos) return "";
  const size_t from = begin + open.size();
  const size_t end = Lower(page).find("</script", from);
  EXPECT_NE(end, std::string::npos);
  return page.substr(from, end - from);
}

// A plan.json as `stsopt plan` writes it (src/io/plan_output.cpp): two alphas, the second
// incomplete; the bay's name tries to end the data's script element.
const char* const kHostileName = "bay</script><script>alert(1)</script><!--";

std::string PlanJson() {
  Json plan = {
      {"bay", kHostileName}, {"moves", 1}, {"legs_per_alpha", 2}, {"alphas", {0.3, 0.6}},
      {"jobs", 1}, {"verify", true}, {"wall_s", 1.5},
      {"totals",
       {{{"alpha", 0.3}, {"legs", 2}, {"converged", 2}, {"verified", 2}, {"complete", true},
         {"time_s", 41.25}, {"energy_J", 5.4e6}, {"energy_kWh", 1.5}, {"peak_power_W", 1.25e6},
         {"moves_per_hour", 87.27272727272727}, {"energy_per_move_J", 5.4e6},
         {"kWh_per_move", 1.5}},
        {{"alpha", 0.6}, {"legs", 2}, {"converged", 1}, {"verified", 1}, {"complete", false}}}},
      {"legs",
       {{{"move", 1}, {"leg", "laden"}, {"box", "ship.rows[0].boxes[0]"}, {"alpha", 0.3},
         {"status", "converged"}, {"verified", true}, {"time_s", 21.0}, {"energy_J", 3.0e6},
         {"peak_power_W", 1.25e6}},
        {{"move", 1}, {"leg", "empty"}, {"box", "</script>"}, {"alpha", 0.3},
         {"status", "converged"}, {"verified", true}, {"time_s", 20.25}, {"energy_J", 2.4e6},
         {"peak_power_W", 0.9e6}},
        {{"move", 1}, {"leg", "laden"}, {"alpha", 0.6}, {"status", "infeasible"}}}}};
  return plan.dump(2);
}

class HtmlReport : public CliTest {};

TEST(HtmlReportPage, TemplateHoldsEachMarkerOnceInOrderAndNothingToLoad) {
  const std::string& page = report::HtmlPageTemplate();
  const size_t css = page.find("/*{{report.css}}*/");
  const size_t data = page.find("{{report.data}}");
  const size_t js = page.find("/*{{report.js}}*/");
  ASSERT_NE(css, std::string::npos);
  ASSERT_NE(data, std::string::npos);
  ASSERT_NE(js, std::string::npos);
  EXPECT_LT(css, data);
  EXPECT_LT(data, js);  // the data is in the document before the script that reads it
  for (const char* marker : {"/*{{report.css}}*/", "{{report.data}}", "/*{{report.js}}*/"})
    EXPECT_EQ(Count(page, marker), 1u) << marker;
  // The style sheet and the script cannot end their own elements early.
  EXPECT_EQ(Lower(report::HtmlPageScript()).find("</script"), std::string::npos);
  EXPECT_EQ(Lower(report::HtmlPageStyle()).find("</style"), std::string::npos);
  EXPECT_GT(report::HtmlPageScript().size(), 5000u);
}

TEST(HtmlReportPage, DataCannotEndItsElementAndReadsBackTheSame) {
  const Json data = {{"title", "a</script><script>alert(1)</script>"},
                     {"other", "</SCRIPT >x<!-- <script>"},
                     {"numbers", {0.1, 1e-300, -2.5}}};
  const std::string page = HtmlReportPage(data.dump());
  // Only the template's own two script elements end.
  EXPECT_EQ(Count(Lower(page), "</script"), Count(Lower(report::HtmlPageTemplate()), "</script"));
  EXPECT_EQ(Count(page, "<!--"), Count(report::HtmlPageTemplate(), "<!--"));
  EXPECT_EQ(Json::parse(DataElement(page)), data);
  // The page is the template with the three parts in place, nothing else changed.
  EXPECT_NE(page.find(report::HtmlPageScript()), std::string::npos);
  EXPECT_NE(page.find(report::HtmlPageStyle()), std::string::npos);
  EXPECT_EQ(page.find("{{report."), std::string::npos);
}

TEST(HtmlReportPage, IsSelfContained) {
  const std::string page = Lower(HtmlReportPage("{}"));
  // No element loads anything: no src or href attribute at all, no linked sheet, no import, no
  // url() in the style; fetch and XMLHttpRequest are not used.
  EXPECT_FALSE(std::regex_search(page, std::regex("\\s(src|href)\\s*=")));
  for (const char* part : {"<link", "@import", "url(", "fetch(", "xmlhttprequest", "<iframe",
                           "<img", "import("})
    EXPECT_EQ(page.find(part), std::string::npos) << part;
  // The only http:// is SVG's namespace name, which createElementNS needs and nothing loads.
  std::string without_namespace = page;
  for (size_t at; (at = without_namespace.find("http://www.w3.org/2000/svg")) != std::string::npos;)
    without_namespace.erase(at, 26);
  EXPECT_EQ(without_namespace.find("http://"), std::string::npos);
  EXPECT_EQ(without_namespace.find("https://"), std::string::npos);
}

TEST_F(HtmlReport, PlanFolderGivesItsTotalsAsTheFrontAndItsLegs) {
  const fs::path folder = work_ / "plan";
  fs::create_directory(folder);
  WriteFile(folder / "plan.json", PlanJson());
  std::string data_text, error;
  ASSERT_TRUE(HtmlReportData(folder.string(), &data_text, &error)) << error;
  const Json data = Json::parse(data_text);
  const Json plan = Json::parse(PlanJson());
  EXPECT_EQ(data["kind"], "plan");
  EXPECT_EQ(data["title"], kHostileName);
  EXPECT_TRUE(data["solutions"].empty());
  // One point per complete alpha: kWh per move against moves per hour, in the file's numbers.
  ASSERT_EQ(data["front"]["points"].size(), 1u);
  const Json& point = data["front"]["points"][0];
  EXPECT_EQ(point["alpha"].get<double>(), 0.3);
  EXPECT_EQ(point["x"].get<double>(), plan["totals"][0]["moves_per_hour"].get<double>());
  EXPECT_EQ(point["y"].get<double>(), plan["totals"][0]["energy_per_move_J"].get<double>());
  EXPECT_EQ(data["front"]["y_unit"]["name"], "kWh");
  EXPECT_EQ(data["units"]["power"]["name"], "kW");  // from the peak, 1.25 MW
  EXPECT_EQ(data["plan"]["totals"].size(), 2u);
  ASSERT_EQ(data["plan"]["legs"].size(), 3u);
  EXPECT_EQ(data["plan"]["legs"][1]["box"], "</script>");
  EXPECT_EQ(data["plan"]["legs"][1]["energy_J"].get<double>(), 2.4e6);

  // Through the command line: the page in the folder, its data the same, escaped.
  const Result result = Run({"report", folder.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string page = ReadFile(folder / "report.html");
  EXPECT_EQ(Json::parse(DataElement(page)), data);
  EXPECT_EQ(page.find("<script>alert"), std::string::npos);
}

TEST_F(HtmlReport, OutWritesElsewhere) {
  fs::create_directory(work_ / "plan");
  WriteFile(work_ / "plan" / "plan.json", PlanJson());
  const Result result = Run({"report", "plan", "--out", "page.html", "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_TRUE(fs::exists(work_ / "page.html"));
  EXPECT_FALSE(fs::exists(work_ / "plan" / "report.html"));
}

// Exit 2, the file and the reason named, nothing written.
void ExpectRefused(const Result& result, const std::string& named, const std::string& reason) {
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find(named), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(reason), std::string::npos) << result.err;
}

TEST_F(HtmlReport, BadFoldersAreRefusedByNameAndNothingIsWritten) {
  ExpectRefused(Run({"report", "missing"}), "'missing'", "no such folder");
  WriteFile(work_ / "a-file", "x");
  ExpectRefused(Run({"report", "a-file"}), "'a-file'", "not a folder");
  fs::create_directory(work_ / "empty");
  ExpectRefused(Run({"report", "empty"}), "'empty'", "none of plan.json, pareto.json and solution.json");

  fs::create_directory(work_ / "broken");
  WriteFile(work_ / "broken" / "pareto.json", "{\"points\": [");
  ExpectRefused(Run({"report", "broken"}), "broken/pareto.json", "line 1");

  fs::create_directory(work_ / "wrong");
  WriteFile(work_ / "wrong" / "plan.json", "{\"bay\": \"b\", \"totals\": {}, \"legs\": []}");
  ExpectRefused(Run({"report", "wrong"}), "wrong/plan.json", "totals: not an array");

  // A sweep whose highlighted folder is gone: named, not silently dropped.
  fs::create_directory(work_ / "sweep");
  WriteFile(work_ / "sweep" / "pareto.json",
            "{\"points\": [], \"highlighted\": [{\"alpha\": 0.5, \"directory\": \"alpha-0.50\"}]}");
  ExpectRefused(Run({"report", "sweep"}), "alpha-0.50", "solution.json");

  fs::create_directory(work_ / "solve");
  WriteFile(work_ / "solve" / "solution.json", "{\"status\": \"converged\"}");
  ExpectRefused(Run({"report", "solve"}), "solve/solution.json", "");

  for (const std::string& file : FilesWritten())
    EXPECT_EQ(file.find("report.html"), std::string::npos) << file;
  EXPECT_EQ(FilesWritten().size(), 5u);  // the inputs above, nothing else
}

}  // namespace
}  // namespace stsopt::testing
