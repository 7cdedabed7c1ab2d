// A bay plan's figures: kWh per move against moves per hour, one point per alpha, and the bay's
// stacks at the start with every laden leg's path at one alpha. Data inline, as every figure.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "report/gnuplot_figure.h"
#include "stsopt/figures.h"
#include "stsopt/pareto.h"
#include "util/format.h"

namespace stsopt {
namespace {

using util::Format;

constexpr double kJoulesPerKwh = 3.6e6;

// "set <axis>range [lo:hi]" around the values with a margin; a span of nothing gets +-1.
std::string PaddedRange(const std::string& axis, const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double margin = *hi - *lo > 1e-9 * std::max(1.0, std::fabs(*hi)) ? 0.08 * (*hi - *lo)
                                                                           : 1.0;
  return Format("set %srange [%.10g:%.10g]\n", axis.c_str(), *lo - margin, *hi + margin);
}

std::string TradeoffScript(const BayPlan& plan) {
  std::vector<std::array<double, 2>> points;
  std::vector<double> xs, ys;
  std::string labels;
  int label = 1;
  for (const PlanTotals& t : plan.totals) {
    if (!t.complete()) continue;
    const std::array<double, 2> at{t.moves_per_hour, t.energy_per_move / kJoulesPerKwh};
    points.push_back(at);
    xs.push_back(at[0]);
    ys.push_back(at[1]);
    labels += Format("set label %d \"%s\" at %.10g,%.10g offset 0.8,0.8 font \",10\"\n",
                     label++, AlphaLabel(t.alpha).c_str(), at[0], at[1]);
  }
  std::string text = report::DataBlock("alphas", points) + labels;
  std::string plot = "plot $alphas using 1:2 with linespoints lw 1.5 lc rgb \"#555555\" pt 7 "
                     "ps 0.8 title \"each alpha (labelled), every leg converged\"";
  if (plan.target) {
    xs.push_back(plan.target->target);
    text += Format("set arrow 1 from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lw 1.5 lc rgb "
                   "\"%s\"\n",
                   plan.target->target, plan.target->target, report::SeriesColour(1));
    plot += Format(", \\\n     1/0 with lines dt 2 lw 1.5 lc rgb \"%s\" title \"target %.1f "
                   "moves per hour\"",
                   report::SeriesColour(1), plan.target->target);
    if (plan.target->met) {
      text += report::DataBlock(
          "chosen", {{plan.target->moves_per_hour, plan.target->energy_per_move / kJoulesPerKwh}});
      plot += Format(", \\\n     $chosen using 1:2 with points pt 7 ps 2.2 lc rgb \"%s\" "
                     "title \"chosen: alpha %s\"",
                     report::SeriesColour(0), AlphaLabel(plan.target->alpha).c_str());
    }
  }
  text += PaddedRange("x", xs) + PaddedRange("y", ys);
  text += "set xlabel \"moves per hour (drive motion alone)\"\nset ylabel \"energy per move "
          "[kWh] (from the grid)\"\nset key top left\n";
  return text + plot + "\n";
}

// The alpha the profile shows: the target's choice, else the lowest with every leg converged,
// else the lowest solved.
double ProfileAlpha(const BayPlan& plan) {
  if (plan.target && plan.target->met) return plan.target->alpha;
  for (const PlanTotals& t : plan.totals)
    if (t.complete()) return t.alpha;
  return plan.alphas.front();
}

std::string ProfileScript(const Bay& bay, const BayPlan& plan) {
  std::string text;
  int id = 1;
  std::vector<double> xs, ys{0.0, bay.rail_height};
  const auto rectangle = [&](double x0, double y0, double x1, double y1, const char* fill) {
    text += Format("set object %d rectangle from %.10g,%.10g to %.10g,%.10g fillcolor rgb "
                   "\"%s\" fillstyle solid 1.0 border lc rgb \"#555555\" behind\n",
                   id++, x0, y0, x1, y1, fill);
    xs.push_back(x0);
    xs.push_back(x1);
  };
  for (const Stack& obstacle : bay.obstacles)
    rectangle(obstacle.from, 0.0, obstacle.to, obstacle.height, "#9a9a9a");
  // A ship row or a lane: its base (hatch cover, tank top or truck deck), then its boxes.
  const auto column = [&](double x, double width, double base, const std::vector<BayBox>& boxes,
                           const char* base_fill) {
    const double x0 = x - width / 2, x1 = x + width / 2;
    if (base > 0.0) rectangle(x0, 0.0, x1, base, base_fill);
    double bottom = base;
    for (const BayBox& box : boxes) {
      rectangle(x0, bottom, x1, bottom + box.height, "#d9c7a3");
      bottom += box.height;
    }
  };
  for (const ShipRow& row : bay.ship.rows) column(row.x, row.width, row.base, row.boxes, "#9a9a9a");
  for (const QuayLane& lane : bay.lanes)
    column(lane.x, lane.width, lane.surface, lane.boxes, "#7f9fbf");
  const double alpha = ProfileAlpha(plan);
  std::string plot;
  size_t drawn = 0;
  for (const LegResult& leg : plan.legs) {
    if (leg.alpha != alpha || leg.kind != LegKind::kLaden || leg.path.empty()) continue;
    text += report::DataBlock(Format("move%d", leg.move + 1), leg.path);
    for (const auto& point : leg.path) xs.push_back(point[0]);
    // A key of a dozen moves still reads; beyond, the colours alone tell the legs apart.
    const std::string title =
        plan.moves <= 12 ? Format("title \"move %d\"", leg.move + 1) : std::string("notitle");
    plot += Format("%s$move%d using 1:2 with lines lw 1.5 lc rgb \"%s\" %s",
                   plot.empty() ? "plot " : ", \\\n     ", leg.move + 1,
                   report::SeriesColour(drawn++), title.c_str());
  }
  xs.push_back(0.0);
  text += PaddedRange("x", xs);
  text += Format("set yrange [0:%.10g]\n", bay.rail_height * 1.05);
  text += Format("set arrow 1 from graph 0, first %.10g to graph 1, first %.10g nohead lw 2 lc "
                 "rgb \"#6b4f2a\"\n",
                 bay.rail_height, bay.rail_height);
  text += "set xlabel \"x [m] (quay and ship)\"\nset ylabel \"height above the ground [m]\"\n"
          "set key outside right top vertical\n";
  text += Format("set title \"%s at the start; the laden legs' payload paths at alpha %s\"\n",
                 bay.name.c_str(), AlphaLabel(alpha).c_str());
  if (plot.empty()) plot = "plot 1/0 notitle";  // no laden leg converged: the stacks alone
  return text + plot + ", \\\n     1/0 with boxes fillcolor rgb \"#d9c7a3\" fillstyle solid 1.0 "
                       "title \"boxes aboard\", \\\n     1/0 with lines lw 2 lc rgb \"#6b4f2a\" "
                       "title \"trolley rail\"\n";
}

}  // namespace

const std::vector<std::string>& PlanFigureNames() {
  static const std::vector<std::string> names{"plan_tradeoff", "bay_profile"};
  return names;
}

bool DrawPlanFigures(const std::string& directory, const Bay& bay, const BayPlan& plan,
                     const FigureOptions& options, std::vector<std::string>* files,
                     std::string* error) {
  if (!options.IsValid(error)) return false;
  if (plan.alphas.empty()) {
    if (error != nullptr) *error = "the plan has no alpha: nothing to draw";
    return false;
  }
  const bool any_complete = std::any_of(plan.totals.begin(), plan.totals.end(),
                                        [](const PlanTotals& t) { return t.complete(); });
  if (any_complete &&
      !report::DrawFigure(directory,
                          {"plan_tradeoff", "kWh per move against moves per hour, per alpha", 900,
                           640, TradeoffScript(plan)},
                          options, files, error))
    return false;
  return report::DrawFigure(directory,
                            {"bay_profile", "the bay's stacks and the laden legs' paths", 1200,
                             600, ProfileScript(bay, plan)},
                            options, files, error);
}

}  // namespace stsopt
