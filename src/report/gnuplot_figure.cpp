#include "report/gnuplot_figure.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <system_error>

#include "stsopt/io.h"
#include "util/format.h"
#include "util/run_process.h"

namespace stsopt {
namespace report {
namespace {

namespace fs = std::filesystem;
using util::Format;

// The terminal set-up shared by every figure; fmt and out may be given with -e.
std::string Preamble(const GnuplotFigure& figure) {
  return Format(
      "# stsopt: %s.\n"
      "# Redraw from the results folder: gnuplot -e \"fmt='svg'\" gnuplot/%s.gp\n"
      "if (!exists(\"fmt\")) fmt = \"png\"\n"
      "if (!exists(\"out\")) out = \"%s.\" . fmt\n"
      "if (fmt eq \"svg\") {\n"
      "  set terminal svg size %d,%d dynamic enhanced font \"DejaVu Sans,13\" "
      "background rgb \"white\"\n"
      "} else {\n"
      "  set terminal pngcairo size %d,%d enhanced font \"DejaVu Sans,11\" "
      "background rgb \"white\"\n"
      "}\n"
      "set output out\n"
      "set encoding utf8\n"
      "set grid lc rgb \"#e0e0e0\"\n"
      "set key box opaque samplen 2\n",
      figure.title.c_str(), figure.name.c_str(), figure.name.c_str(), figure.width,
      figure.height, figure.width, figure.height);
}

}  // namespace

std::string DataBlock(const std::string& name, const std::vector<std::array<double, 2>>& rows) {
  std::string text = "$" + name + " << EOD\n";
  for (const auto& row : rows) text += Format("%.10g %.10g\n", row[0], row[1]);
  return text + "EOD\n";
}

std::string AxisRange(const std::string& axis, const std::vector<double>& values) {
  if (values.empty()) return "set " + axis + "range [*:*]\n";
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double size = std::max(std::fabs(*lo), std::fabs(*hi));
  if (*hi - *lo > 1e-9 * size) return "set " + axis + "range [*:*]\n";
  const double half = size > 0 ? 0.05 * size : 1.0;  // 5 % of the value either side
  return Format("set %srange [%.10g:%.10g]\n", axis.c_str(), *lo - half, *hi + half);
}

const char* SeriesColour(size_t index) {
  static const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                         "#E69F00", "#56B4E9", "#F0E442", "#000000"};
  return kColours[index % (sizeof(kColours) / sizeof(kColours[0]))];
}

bool DrawFigure(const std::string& directory, const GnuplotFigure& figure,
                const FigureOptions& options, std::vector<std::string>* files,
                std::string* error) {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  const fs::path folder = directory.empty() ? "." : directory;
  if (!CreateOutputDirectory((folder / "gnuplot").string(), error)) return false;
  std::error_code code;
  const std::string script_name = "gnuplot/" + figure.name + ".gp";
  if (!WriteFileAtomically((folder / script_name).string(), Preamble(figure) + figure.body,
                           error))
    return false;
  for (const std::string& format : options.formats) {
    const std::string image = figure.name + "." + format;
    const std::string partial = "." + image + ".partial";
    const util::ProcessResult run = util::RunProcess(
        {options.gnuplot, "-e", "fmt='" + format + "'; out='" + partial + "'", script_name},
        folder.string());
    if (!run.started || run.exit_code != 0 || !run.error_output.empty()) {
      fs::remove(folder / partial, code);
      return fail(Format("gnuplot failed on %s (exit code %d): %s", script_name.c_str(),
                         run.exit_code, run.error_output.c_str()));
    }
    fs::rename(folder / partial, folder / image, code);
    if (code)
      return fail("cannot rename to \"" + (folder / image).string() + "\": " + code.message());
    if (files != nullptr) files->push_back((folder / image).string());
  }
  return true;
}

}  // namespace report

bool FigureOptions::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (formats.empty()) return fail("formats: the list is empty");
  std::set<std::string> seen;
  for (const std::string& format : formats) {
    if (format != "png" && format != "svg")
      return fail("formats: '" + format + "' is not one of png, svg");
    if (!seen.insert(format).second) return fail("formats: '" + format + "' is given twice");
  }
  if (gnuplot.empty()) return fail("gnuplot: the program name is empty");
  return true;
}

}  // namespace stsopt
