// The HTML report's page template, compiled in from src/report/html/ (CMakeLists.txt): the
// page with its markers, the style sheet and the script.
#pragma once

#include <string>

namespace stsopt::report {

// report.html: "/*{{report.css}}*/" inside <style>, "{{report.data}}" inside
// <script type="application/json" id="stsopt-data"> and "/*{{report.js}}*/" inside the
// <script> after it, in that order.
const std::string& HtmlPageTemplate();
const std::string& HtmlPageStyle();   // report.css
const std::string& HtmlPageScript();  // report.js

}  // namespace stsopt::report
