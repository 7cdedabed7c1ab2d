// The sweep's figures: the front (paper Fig. 4) drawn here, and the highlighted solutions
// through DrawSolutionFigures. Every script carries its data inline (datablocks), so that it
// redraws from DIR with `gnuplot -e "fmt='svg'" gnuplot/<name>.gp`.
#include <algorithm>
#include <array>
#include <cmath>

#include "report/energy_share_figure.h"
#include "report/gnuplot_figure.h"
#include "stsopt/figures.h"
#include "util/format.h"
#include "util/human_units.h"

namespace stsopt {
namespace {

using util::Format;

// How the front's points are placed: divided by the references (relative) or absolute.
struct FrontAxes {
  double t_ref = 1.0, e_ref = 1.0;
  std::string x_label, y_label;
  std::array<double, 2> Place(const ParetoPoint& p) const {
    return {p.final_time / t_ref, p.energy_total() / e_ref};
  }
};

// Relative to the slowest time and the fastest energy, as the paper draws it. A ratio to an
// energy of either sign reads wrongly (a negative point would be "more" regeneration and
// "higher" at once), so when any energy is <= 0 the front is drawn absolute, in s and in the
// energy unit its magnitude calls for.
FrontAxes AxesFor(const ParetoFront& front) {
  const ParetoPoint* slow = front.slowest();
  const ParetoPoint* fast = front.fastest();
  double largest = 0;
  bool all_positive = true;
  for (const ParetoPoint& p : front.points) {
    if (!p.converged()) continue;
    largest = std::max(largest, std::fabs(p.energy_total()));
    all_positive = all_positive && p.energy_total() > 0;
  }
  FrontAxes axes;
  if (all_positive) {
    axes.t_ref = slow->final_time;
    axes.e_ref = fast->energy_total();
    const util::Unit unit = util::EnergyUnitFor(axes.e_ref);
    axes.x_label = Format("time relative to alpha = %s:  t_f / %.4g s",
                          AlphaLabel(slow->alpha).c_str(), axes.t_ref);
    axes.y_label = Format("energy relative to alpha = %s:  E / %s",
                          AlphaLabel(fast->alpha).c_str(), util::FormatIn(axes.e_ref, unit).c_str());
    return axes;
  }
  const util::Unit unit = util::EnergyUnitFor(largest);
  axes.e_ref = unit.si;
  axes.x_label = "final time t_f [s]";
  axes.y_label = Format("energy E [%s] (absolute: some energies are <= 0)", unit.name);
  return axes;
}

std::string ParetoScript(const ParetoFront& front, const std::vector<double>& highlight) {
  const FrontAxes axes = AxesFor(front);
  std::vector<std::array<double, 2>> line, dominated;
  std::vector<double> xs, ys;
  for (const ParetoPoint& p : front.points) {
    if (!p.converged()) continue;
    const std::array<double, 2> at = axes.Place(p);
    (p.dominated ? dominated : line).push_back(at);
    xs.push_back(at[0]);
    ys.push_back(at[1]);
  }
  std::string text = report::DataBlock("front", line);
  if (!dominated.empty()) text += report::DataBlock("dominated", dominated);
  text += "set xlabel \"" + axes.x_label + "\"\nset ylabel \"" + axes.y_label + "\"\n";
  // A one-point front spans no range: gnuplot would warn, and a warning fails the figure.
  text += report::AxisRange("x", xs) + report::AxisRange("y", ys);
  text += "set key top right\nset offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n";
  std::string plot =
      "plot $front using 1:2 with linespoints lw 1.5 lc rgb \"#555555\" pt 7 ps 0.5 "
      "title \"converged alphas\"";
  if (!dominated.empty())
    plot += ", \\\n     $dominated using 1:2 with points pt 2 ps 1.4 lc rgb \"#999999\" "
            "title \"dominated (local minimum)\"";
  for (size_t i = 0; i < highlight.size(); ++i) {
    for (const ParetoPoint& p : front.points) {
      if (std::fabs(p.alpha - highlight[i]) > 1e-9 || !p.converged()) continue;
      text += report::DataBlock(Format("h%zu", i), {axes.Place(p)});
      plot += Format(", \\\n     $h%zu using 1:2 with points pt 7 ps 2.2 lc rgb \"%s\" "
                     "title \"alpha = %s\"", i, report::SeriesColour(i),
                     AlphaLabel(p.alpha).c_str());
    }
  }
  return text + plot + "\n";
}

}  // namespace

const std::vector<std::string>& ParetoFigureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all{"pareto", "energy_shares"};
    for (const std::string& name : SolutionFigureNames()) all.push_back(name);
    return all;
  }();
  return names;
}

bool DrawParetoFigures(const std::string& directory, const ParetoFront& front,
                       const FigureOptions& options, std::vector<std::string>* files,
                       std::string* error) {
  if (!options.IsValid(error)) return false;
  if (front.converged_count() == 0) {
    if (error != nullptr) *error = "no alpha converged: nothing to draw";
    return false;
  }
  std::vector<double> highlight;
  for (const Solution& s : front.highlighted) highlight.push_back(s.scenario.alpha);
  if (!report::DrawFigure(directory,
                          {"pareto", "Pareto front of time against energy (paper Fig. 4)", 900,
                           640, ParetoScript(front, highlight)},
                          options, files, error))
    return false;

  // Where the energy of each converged highlighted solution goes.
  std::vector<const Solution*> shared;
  for (const Solution& s : front.highlighted)
    if (s.summary.converged() && !s.trajectory.empty()) shared.push_back(&s);
  if (!shared.empty() &&
      !report::DrawFigure(directory,
                          {"energy_shares", "each loss's share of the grid energy", 1000, 640,
                           report::EnergyShareScript(shared)},
                          options, files, error))
    return false;

  // The converged highlighted solutions, each keeping its highlight colour, and the drive
  // replay of each that was verified.
  std::vector<FigureSolution> solutions;
  for (size_t i = 0; i < front.highlighted.size(); ++i) {
    const Solution& s = front.highlighted[i];
    if (!s.summary.converged() || s.trajectory.empty()) continue;
    FigureSolution drawn{&s, i};
    if (front.verification_of(i) != nullptr && i < front.drive_replays.size())
      drawn.drive_replay = &front.drive_replays[i];
    solutions.push_back(drawn);
  }
  return DrawSolutionFigures(directory, solutions, options, files, error);
}

}  // namespace stsopt
