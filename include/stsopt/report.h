// The interactive HTML report (`stsopt report`): one self-contained page, its scripts and data
// inline, for a solve's, a sweep's or a bay plan's output folder (README, "Report").
#pragma once

#include <string>

namespace stsopt {

// The page's name in an output folder: DIR/report.html.
inline constexpr const char* kHtmlReportFile = "report.html";

// What the page shows of `directory`, as JSON (SI throughout, plus the human units the page
// draws in): the kind ("solve", "pareto" or "plan", from DIR/plan.json, DIR/pareto.json or
// DIR/solution.json, in that order), the front (a sweep's points, or a plan's kWh per move
// against moves per hour per alpha), every solution the folder holds (its scene, trajectory
// and verification), and a plan's totals and legs. Reads nothing but DIR's files; on failure
// names the file and the reason (no such folder, none of the three files, a file unreadable or
// not as stsopt writes it).
bool HtmlReportData(const std::string& directory, std::string* data_json, std::string* error);

// The page: the template (src/report/html/, compiled in) with `data_json` in a
// <script type="application/json"> element, escaped so that no text in it can end the element.
std::string HtmlReportPage(const std::string& data_json);

// HtmlReportData of `directory`, written as HtmlReportPage to `path` atomically.
bool WriteHtmlReport(const std::string& directory, const std::string& path, std::string* error);

}  // namespace stsopt
