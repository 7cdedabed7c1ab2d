// gnuplot scripts for the figures of one or more solutions (paper Figs. 5-8, power, and the
// same against time), each plan solid and its drive replay, when given, dashed in its colour.
// Every script carries its data inline, so that it redraws from DIR.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "model/crane_model.h"
#include "report/gnuplot_figure.h"
#include "stsopt/figures.h"
#include "util/format.h"
#include "util/human_units.h"

namespace stsopt {
namespace {

using util::Format;
using Rows = std::vector<std::array<double, 2>>;
using PlanColumn = std::function<double(const TrajectoryPoint&)>;
using ReplayColumn = std::function<double(const ReplaySample&)>;

// What the figures draw of each replay: its uniform samples, thinned to about this many.
constexpr size_t kReplayRows = 1500;

// An axis quantity of the plan and, where the replay has it too, of the replay. `inputs`: the
// plan's value is its interval's force, drawn as steps from the interval ends.
struct Quantity {
  std::string label;  // with its unit
  PlanColumn plan;
  ReplayColumn replay;  // empty: the replay is not drawn for this quantity
  bool inputs = false;
};

// The axes' units, from the largest magnitudes drawn (util/human_units decides); lengths
// stay in m and times in s.
struct FigureUnits {
  util::Unit energy, power, force;
};

FigureUnits FigureUnitsFor(const std::vector<FigureSolution>& solutions) {
  double energy = 0, power = 0, force = 0;
  for (const FigureSolution& s : solutions) {
    for (const TrajectoryPoint& p : s.solution->trajectory) {
      energy = std::max(energy, std::fabs(p.E_T + p.E_H));
      power = std::max({power, std::fabs(p.P_T), std::fabs(p.P_H), std::fabs(p.P_grid)});
      force = std::max({force, std::fabs(p.F_T), std::fabs(p.F_H)});
    }
  }
  return {util::EnergyUnitFor(energy), util::PowerUnitFor(power), util::ForceUnitFor(force)};
}

std::string WithUnit(const std::string& what, const util::Unit& unit) {
  return what + " [" + unit.name + "]";
}

Rows PlanRows(const Solution& s, const Quantity& abscissa, const Quantity& q) {
  Rows rows;
  for (const TrajectoryPoint& p : s.trajectory)
    if (!q.inputs || p.is_interval_end) rows.push_back({abscissa.plan(p), q.plan(p)});
  return rows;
}

// The replay's uniform samples, every stride-th, and its last sample, where it ends.
Rows ReplayRows(const Replay& replay, const Quantity& abscissa, const Quantity& q) {
  std::vector<const ReplaySample*> uniform;
  for (const ReplaySample& sample : replay.samples)
    if (sample.on_uniform_grid) uniform.push_back(&sample);
  const size_t stride = std::max<size_t>(1, (uniform.size() + kReplayRows - 1) / kReplayRows);
  Rows rows;
  for (size_t i = 0; i < uniform.size(); i += stride)
    rows.push_back({abscissa.replay(*uniform[i]), q.replay(*uniform[i])});
  if (!replay.samples.empty())
    rows.push_back({abscissa.replay(replay.samples.back()), q.replay(replay.samples.back())});
  return rows;
}

std::string AlphaTitle(double alpha) { return "alpha = " + AlphaLabel(alpha); }

// Quantity j of every solution against `abscissa`: its datablocks ($q<j>a<i> for the plans,
// $r<j>a<i> for the replays), the y range (`y_range`, or one that fits the data), and the plot
// command. `tail` is appended to the plot (legend-only entries).
std::string QuantityPlot(const std::vector<FigureSolution>& solutions, const Quantity& abscissa,
                         size_t j, const Quantity& q, const std::string& y_range = "",
                         const std::string& tail = "") {
  std::string blocks, plot = "plot ";
  std::vector<double> values;
  auto add = [&](const std::string& name, const Rows& rows, const std::string& style) {
    blocks += report::DataBlock(name, rows);
    for (const auto& row : rows) values.push_back(row[1]);
    plot += (plot == "plot " ? "" : ", \\\n     ") + Format("$%s using 1:2 ", name.c_str()) + style;
  };
  for (size_t i = 0; i < solutions.size(); ++i) {
    const FigureSolution& s = solutions[i];
    add(Format("q%zua%zu", j, i), PlanRows(*s.solution, abscissa, q),
        Format("with %s lw 2 lc rgb \"%s\" title \"%s\"", q.inputs ? "steps" : "lines",
               report::SeriesColour(s.colour), AlphaTitle(s.solution->scenario.alpha).c_str()));
  }
  bool replayed = false;
  for (size_t i = 0; i < solutions.size(); ++i) {
    const FigureSolution& s = solutions[i];
    if (s.drive_replay == nullptr || !q.replay) continue;
    add(Format("r%zua%zu", j, i), ReplayRows(*s.drive_replay, abscissa, q),
        Format("with lines lw 1.5 dt 2 lc rgb \"%s\" notitle", report::SeriesColour(s.colour)));
    replayed = true;
  }
  if (replayed)
    plot += ", \\\n     1/0 with lines lw 1.5 dt 2 lc rgb \"#555555\" "
            "title \"drive replay (dashed)\"";
  return blocks + (y_range.empty() ? report::AxisRange("y", values) : y_range) + plot + tail +
         "\n";
}

// Panels of quantities against `abscissa`: `columns` side by side, the legend in the first.
std::string PanelFigure(const std::vector<FigureSolution>& solutions, const Quantity& abscissa,
                        const std::array<double, 2>& span, const std::vector<Quantity>& quantities,
                        int columns) {
  const int rows = static_cast<int>((quantities.size() + columns - 1) / columns);
  std::string text = Format("set multiplot layout %d,%d\n", rows, columns);
  text += Format("set xrange [%.10g:%.10g]\n", span[0], span[1]);
  text += "set xlabel \"" + abscissa.label + "\"\n";
  for (size_t j = 0; j < quantities.size(); ++j) {
    text += "set ylabel \"" + quantities[j].label + "\"\n";
    text += j == 0 ? "set key top right\n" : "unset key\n";
    text += QuantityPlot(solutions, abscissa, j, quantities[j]);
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

std::string TrajectoryScript(const Scenario& sc, const std::vector<FigureSolution>& solutions,
                             const Quantity& by_x, const std::array<double, 2>& span,
                             const Quantity& height) {
  std::string text = StackObjects(sc);
  text += Format("set arrow 100 from %.10g,0 to %.10g,0 nohead lw 3 lc rgb \"#6b4f2a\" front\n",
                 span[0], span[1]);
  text += Format("set xrange [%.10g:%.10g]\n", span[0], span[1]);
  text += "set xlabel \"" + by_x.label + "\"\nset ylabel \"payload " + height.label + "\"\n" +
          "set key outside right top vertical\n";
  // From the ground to the rail, whatever the data spans.
  return text + QuantityPlot(solutions, by_x, 0, height,
                             Format("set yrange [-0.02:%.10g]\n", sc.rail_height),
                             ", \\\n     1/0 with boxes fillcolor rgb \"#c9c9c9\" fillstyle "
                             "solid 1.0 title \"container stacks\", \\\n     1/0 with "
                             "lines lw 3 lc rgb \"#6b4f2a\" title \"ground\"");
}

// What the grid sees against time, with limits.grid_power when there is one; with a DC-bus
// store also the bus demand it shaves (the same trajectory without it) and its charge.
std::string GridPowerScript(const std::vector<FigureSolution>& solutions, const Quantity& by_t,
                            const std::array<double, 2>& span, const util::Unit& power) {
  const Scenario& scenario = solutions.front().solution->scenario;
  const double kW = power.si;
  const Quantity grid{WithUnit("grid power P_{grid}", power),
                      [kW](const TrajectoryPoint& p) { return p.P_grid / kW; }, {}};
  const Quantity bus{WithUnit("bus demand P_{grid} - P_{storage}", power),
                     [kW](const TrajectoryPoint& p) { return (p.P_grid - p.P_storage) / kW; }, {}};
  const bool stored = scenario.drives.storage.has_value();
  const double capacity = stored ? scenario.drives.storage->capacity : 1.0;
  const util::Unit charge_unit = util::EnergyUnitFor(capacity);
  const double kWh = charge_unit.si;
  const Quantity charge{WithUnit("stored charge SOC", charge_unit),
                        [kWh](const TrajectoryPoint& p) { return p.SOC / kWh; }, {}};
  std::string text = Format("set multiplot layout %d,1\n", stored ? 3 : 1);
  // Headroom on the autoscaled power axes: a limit on a tick would lie on the frame, unseen.
  text += "set offsets 0, 0, graph 0.08, graph 0.08\n";
  text += Format("set xrange [%.10g:%.10g]\nset xlabel \"%s\"\n", span[0], span[1],
                 by_t.label.c_str());
  std::string limit;
  if (scenario.limits.grid_power) {
    limit = Format(", \\\n     %.10g with lines lw 1.5 dt 3 lc rgb \"#555555\" title "
                   "\"grid power limit\"", *scenario.limits.grid_power / kW);
  }
  text += "set ylabel \"" + grid.label + "\"\nset key top right\n";
  text += QuantityPlot(solutions, by_t, 0, grid, "", limit);
  if (stored) {
    text += "set ylabel \"" + bus.label + "\"\nunset key\n" +
            QuantityPlot(solutions, by_t, 1, bus, "", limit);
    text += "set ylabel \"" + charge.label + "\"\n" +
            QuantityPlot(solutions, by_t, 2, charge,
                         Format("set yrange [0:%.10g]\n", 1.05 * capacity / kWh));
  }
  return text + "unset multiplot\n";
}

}  // namespace

const std::vector<std::string>& SolutionFigureNames() {
  static const std::vector<std::string> names{"trajectories", "inputs",        "energy",
                                              "hoist_sway",   "power",         "time_profiles",
                                              "grid_power"};
  return names;
}

bool DrawSolutionFigures(const std::string& directory, const std::vector<FigureSolution>& solutions,
                         const FigureOptions& options, std::vector<std::string>* files,
                         std::string* error) {
  if (!options.IsValid(error)) return false;
  for (const FigureSolution& s : solutions) {
    if (s.solution == nullptr || s.solution->trajectory.empty()) {
      if (error != nullptr) *error = "a figure's solution has no trajectory";
      return false;
    }
  }
  if (solutions.empty()) return true;
  using namespace model;
  const Scenario& scenario = solutions.front().solution->scenario;
  const double h = scenario.rail_height;
  const FigureUnits units = FigureUnitsFor(solutions);
  // x grows to the right whichever way the move goes (a loading move runs right to left).
  const std::array<double, 2> x_span{std::min(scenario.start.x, scenario.end.x),
                                     std::max(scenario.start.x, scenario.end.x)};
  std::array<double, 2> t_span{0, 0};
  for (const FigureSolution& s : solutions) t_span[1] = std::max(t_span[1], s.solution->final_time);
  const double kN = units.force.si, kW = units.power.si, kWh = units.energy.si;

  const Quantity by_x{"payload position x_p [m]", [](const TrajectoryPoint& p) { return p.x_p; },
                      [](const ReplaySample& r) { return r.state[kPosition]; }};
  const Quantity by_t{"time t [s]", [](const TrajectoryPoint& p) { return p.t; },
                      [](const ReplaySample& r) { return r.t; }};
  const Quantity height{"height above ground h - y_p [m]",
                        [h](const TrajectoryPoint& p) { return h - p.y_p; },
                        [h](const ReplaySample& r) { return h - r.state[kDepth]; }};
  const Quantity trolley_force{WithUnit("trolley force F_T", units.force),
                               [kN](const TrajectoryPoint& p) { return p.F_T / kN; },
                               [kN](const ReplaySample& r) { return r.force[0] / kN; }, true};
  const Quantity hoist_force{WithUnit("hoist force F_H", units.force),
                             [kN](const TrajectoryPoint& p) { return p.F_H / kN; },
                             [kN](const ReplaySample& r) { return r.force[1] / kN; }, true};
  const Quantity energy{WithUnit("energy E_T + E_H", units.energy),
                        [kWh](const TrajectoryPoint& p) { return (p.E_T + p.E_H) / kWh; }, {}};
  const Quantity rope{"rope length l [m]", [](const TrajectoryPoint& p) { return p.l; },
                      [](const ReplaySample& r) { return r.state[kRope]; }};
  const Quantity sway{"sway angle {/Symbol q} [rad]",
                      [](const TrajectoryPoint& p) { return p.theta; },
                      [](const ReplaySample& r) { return r.state[kSway]; }};
  const Quantity trolley_power{WithUnit("trolley power P_T", units.power),
                               [kW](const TrajectoryPoint& p) { return p.P_T / kW; }, {}};
  const Quantity hoist_power{WithUnit("hoist power P_H", units.power),
                             [kW](const TrajectoryPoint& p) { return p.P_H / kW; }, {}};
  const Quantity grid_power{WithUnit("grid power P_{grid}", units.power),
                            [kW](const TrajectoryPoint& p) { return p.P_grid / kW; }, {}};

  const std::vector<report::GnuplotFigure> figures{
      {"trajectories", "payload path over the stacks (paper Fig. 5)", 1100, 560,
       TrajectoryScript(scenario, solutions, by_x, x_span, height)},
      {"inputs", "trolley and hoist forces (paper Fig. 6)", 900, 760,
       PanelFigure(solutions, by_x, x_span, {trolley_force, hoist_force}, 1)},
      {"energy", "energy used so far (paper Fig. 7)", 900, 560,
       PanelFigure(solutions, by_x, x_span, {energy}, 1)},
      {"hoist_sway", "rope length and sway (paper Fig. 8)", 900, 760,
       PanelFigure(solutions, by_x, x_span, {rope, sway}, 1)},
      {"power", "drive and grid power against time", 900, 1000,
       PanelFigure(solutions, by_t, t_span, {trolley_power, hoist_power, grid_power}, 1)},
      {"time_profiles", "the transfer against time", 1200, 1000,
       PanelFigure(solutions, by_t, t_span, {height, energy, trolley_force, hoist_force, rope, sway}, 2)},
      {"grid_power", "what the grid sees against time", 900,
       scenario.drives.storage ? 1000 : 520, GridPowerScript(solutions, by_t, t_span, units.power)},
  };
  for (const report::GnuplotFigure& figure : figures)
    if (!report::DrawFigure(directory, figure, options, files, error)) return false;
  return true;
}

}  // namespace stsopt
