// gnuplot scripts for the sweep's figures. Every script carries its data inline (datablocks),
// so that it redraws from DIR with `gnuplot -e "fmt='svg'" gnuplot/<name>.gp`.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "report/gnuplot_figure.h"
#include "stsopt/figures.h"
#include "stsopt/io.h"
#include "util/format.h"

namespace stsopt {
namespace {

using util::Format;

// One column of a highlighted solution against x_p or t; `inputs` keeps the interval ends
// only, whose F is the interval's own (drawn with steps: constant over each interval).
using Column = std::function<double(const TrajectoryPoint&)>;
std::vector<std::array<double, 2>> Series(const Solution& s, const Column& abscissa,
                                          const Column& ordinate, bool inputs = false) {
  std::vector<std::array<double, 2>> rows;
  for (const TrajectoryPoint& p : s.trajectory) {
    if (inputs && !p.is_interval_end) continue;
    rows.push_back({abscissa(p), ordinate(p)});
  }
  return rows;
}

std::string AlphaTitle(double alpha) { return "alpha = " + AlphaLabel(alpha); }

struct Quantity {
  std::string label;  // axis label with unit
  Column value;
  bool inputs = false;
};

// The highlighted solutions' datablocks for `quantities` against `abscissa`, named q<j>a<i>.
std::string QuantityBlocks(const std::vector<const Solution*>& solutions, const Column& abscissa,
                           const std::vector<Quantity>& quantities) {
  std::string text;
  for (size_t j = 0; j < quantities.size(); ++j)
    for (size_t i = 0; i < solutions.size(); ++i)
      text += report::DataBlock(Format("q%zua%zu", j, i),
                    Series(*solutions[i], abscissa, quantities[j].value, quantities[j].inputs));
  return text;
}

// plot of quantity j for every highlighted solution (colours by highlight position).
std::string QuantityPlot(const std::vector<const Solution*>& solutions,
                         const std::vector<size_t>& colours, size_t j, const Quantity& q) {
  std::string plot = "plot ";
  for (size_t i = 0; i < solutions.size(); ++i) {
    plot += Format("%s$q%zua%zu using 1:2 with %s lw 2 lc rgb \"%s\" title \"%s\"",
                   i == 0 ? "" : ", \\\n     ", j, i, q.inputs ? "steps" : "lines",
                   report::SeriesColour(colours[i]), AlphaTitle(solutions[i]->scenario.alpha).c_str());
  }
  return plot + "\n";
}

// Panels of quantities against x_p or t: `columns` side by side, the legend in the first.
std::string PanelFigure(const std::vector<const Solution*>& solutions,
                        const std::vector<size_t>& colours, const Column& abscissa,
                        const std::string& abscissa_label, const std::vector<Quantity>& quantities,
                        int columns) {
  const int rows = static_cast<int>((quantities.size() + columns - 1) / columns);
  std::string text = QuantityBlocks(solutions, abscissa, quantities);
  text += Format("set multiplot layout %d,%d\n", rows, columns);
  text += "set xlabel \"" + abscissa_label + "\"\n";
  for (size_t j = 0; j < quantities.size(); ++j) {
    text += "set ylabel \"" + quantities[j].label + "\"\n";
    text += j == 0 ? "set key top right\n" : "unset key\n";
    text += QuantityPlot(solutions, colours, j, quantities[j]);
  }
  return text + "unset multiplot\n";
}

std::string StackObjects(const Scenario& scenario) {
  std::string text;
  int id = 1;
  for (const Stack& stack : scenario.stacks) {
    text += Format("set object %d rectangle from %.10g,0 to %.10g,%.10g fillcolor rgb "
                   "\"#c9c9c9\" fillstyle solid 1.0 border lc rgb \"#7a7a7a\" behind\n",
                   id++, stack.from, stack.to, stack.height);
  }
  return text;
}

std::string ParetoScript(const ParetoFront& front, const std::vector<double>& highlight) {
  const ParetoPoint* slow = front.slowest();
  const ParetoPoint* fast = front.fastest();
  // Divided by |E_fast| so that a negative (regenerating) reference keeps "up" meaning more
  // energy; by 1 J when it is 0.
  const double t_ref = slow->final_time;
  const double e_ref = fast->energy_total() != 0 ? std::fabs(fast->energy_total()) : 1.0;
  std::vector<std::array<double, 2>> line, dominated;
  for (const ParetoPoint& p : front.points) {
    if (!p.converged()) continue;
    (p.dominated ? dominated : line).push_back({p.final_time / t_ref, p.energy_total() / e_ref});
  }
  std::string text = report::DataBlock("front", line);
  if (!dominated.empty()) text += report::DataBlock("dominated", dominated);
  text += Format("set xlabel \"time relative to alpha = %s:  t_f / %.4g s\"\n",
                 AlphaLabel(slow->alpha).c_str(), t_ref);
  text += fast->energy_total() != 0
              ? Format("set ylabel \"energy relative to alpha = %s:  E / |%.4g J|\"\n",
                       AlphaLabel(fast->alpha).c_str(), fast->energy_total())
              : std::string("set ylabel \"energy E [J]\"\n");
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
      text += report::DataBlock(Format("h%zu", i),
                                {{p.final_time / t_ref, p.energy_total() / e_ref}});
      plot += Format(", \\\n     $h%zu using 1:2 with points pt 7 ps 2.2 lc rgb \"%s\" "
                     "title \"%s\"", i, report::SeriesColour(i), AlphaTitle(p.alpha).c_str());
    }
  }
  return text + plot + "\n";
}

std::string TrajectoryScript(const ParetoFront& front, const std::vector<const Solution*>& sols,
                             const std::vector<size_t>& colours) {
  const Scenario& sc = front.scenario;
  const double h = sc.rail_height;
  // x grows to the right whichever way the move goes (a loading move runs right to left).
  const double x_from = std::min(sc.start.x, sc.end.x), x_to = std::max(sc.start.x, sc.end.x);
  std::string text = StackObjects(sc);
  text += Format("set arrow 100 from %.10g,0 to %.10g,0 nohead lw 3 lc rgb \"#6b4f2a\" front\n",
                 x_from, x_to);
  text += Format("set xrange [%.10g:%.10g]\nset yrange [-0.02:%.10g]\n", x_from, x_to, h);
  text += "set xlabel \"payload position x_p [m]\"\n"
          "set ylabel \"payload height above ground h - y_p [m]\"\n"
          "set key outside right top vertical\n";
  std::vector<Quantity> height{{"", [h](const TrajectoryPoint& p) { return h - p.y_p; }}};
  text += QuantityBlocks(sols, [](const TrajectoryPoint& p) { return p.x_p; }, height);
  std::string plot = QuantityPlot(sols, colours, 0, height[0]);
  plot.pop_back();  // the newline: two legend-only entries follow
  plot += ", \\\n     1/0 with boxes fillcolor rgb \"#c9c9c9\" fillstyle solid 1.0 "
          "title \"container stacks\", \\\n     1/0 with lines lw 3 lc rgb \"#6b4f2a\" "
          "title \"ground\"\n";
  return text + plot;
}

}  // namespace

const std::vector<std::string>& ParetoFigureNames() {
  static const std::vector<std::string> names{"pareto", "trajectories", "inputs",
                                              "energy", "hoist_sway",   "time_profiles"};
  return names;
}

bool DrawParetoFigures(const std::string& directory, const ParetoFront& front,
                       const FigureOptions& options, std::vector<std::string>* files,
                       std::string* error) {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (!options.IsValid(error)) return false;
  if (front.converged_count() == 0) return fail("no alpha converged: nothing to draw");

  // The converged highlighted solutions, each keeping its highlight colour.
  std::vector<const Solution*> solutions;
  std::vector<size_t> colours;
  std::vector<double> highlight;
  for (size_t i = 0; i < front.highlighted.size(); ++i) {
    highlight.push_back(front.highlighted[i].scenario.alpha);
    if (front.highlighted[i].summary.converged() && !front.highlighted[i].trajectory.empty()) {
      solutions.push_back(&front.highlighted[i]);
      colours.push_back(i);
    }
  }

  const Column by_x = [](const TrajectoryPoint& p) { return p.x_p; };
  const Column by_t = [](const TrajectoryPoint& p) { return p.t; };
  const double h = front.scenario.rail_height;
  const Quantity trolley_force{"trolley force F_T [N]",
                               [](const TrajectoryPoint& p) { return p.F_T; }, true};
  const Quantity hoist_force{"hoist force F_H [N]",
                             [](const TrajectoryPoint& p) { return p.F_H; }, true};
  const Quantity energy{"energy E_T + E_H [J]",
                        [](const TrajectoryPoint& p) { return p.E_T + p.E_H; }};
  const Quantity rope{"rope length l [m]", [](const TrajectoryPoint& p) { return p.l; }};
  const Quantity sway{"sway angle {/Symbol q} [rad]",
                      [](const TrajectoryPoint& p) { return p.theta; }};
  const Quantity height{"height above ground h - y_p [m]",
                        [h](const TrajectoryPoint& p) { return h - p.y_p; }};
  const std::string x_label = "payload position x_p [m]";

  std::vector<report::GnuplotFigure> figures;
  figures.push_back({"pareto", "Pareto front of time against energy (paper Fig. 4)", 900, 640,
                     ParetoScript(front, highlight)});
  if (!solutions.empty()) {
    figures.push_back({"trajectories", "payload path over the stacks (paper Fig. 5)", 1100, 560,
                       TrajectoryScript(front, solutions, colours)});
    figures.push_back({"inputs", "trolley and hoist forces (paper Fig. 6)", 900, 760,
                       PanelFigure(solutions, colours, by_x, x_label,
                                   {trolley_force, hoist_force}, 1)});
    figures.push_back({"energy", "energy used so far (paper Fig. 7)", 900, 560,
                       PanelFigure(solutions, colours, by_x, x_label, {energy}, 1)});
    figures.push_back({"hoist_sway", "rope length and sway (paper Fig. 8)", 900, 760,
                       PanelFigure(solutions, colours, by_x, x_label, {rope, sway}, 1)});
    figures.push_back({"time_profiles", "the transfer against time", 1200, 1000,
                       PanelFigure(solutions, colours, by_t, "time t [s]",
                                   {height, energy, trolley_force, hoist_force, rope, sway},
                                   2)});
  }

  for (const report::GnuplotFigure& figure : figures)
    if (!report::DrawFigure(directory, figure, options, files, error)) return false;
  return true;
}

}  // namespace stsopt
