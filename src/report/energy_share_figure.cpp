#include "report/energy_share_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "report/energy_shares.h"
#include "report/gnuplot_figure.h"
#include "stsopt/pareto.h"
#include "util/format.h"
#include "util/human_units.h"

namespace stsopt::report {

std::string EnergyShareScript(const std::vector<const Solution*>& solutions) {
  using util::Format;
  // The parts in the order they first appear, so each keeps one colour across the bars.
  std::vector<std::string> names;
  std::vector<std::vector<EnergyShare>> bars;
  double largest = 0.0;
  for (const Solution* s : solutions) {
    bars.push_back(EnergySharesOf(*s));
    double up = 0.0, down = 0.0;
    for (const EnergyShare& share : bars.back()) {
      if (std::find(names.begin(), names.end(), share.name) == names.end())
        names.push_back(share.name);
      (share.energy >= 0 ? up : down) += share.energy;
    }
    largest = std::max({largest, up, -down});
  }
  const util::Unit unit = util::EnergyUnitFor(largest);
  constexpr double kHalfWidth = 0.3;
  std::map<std::string, std::string> rows;
  std::string totals = "$total << EOD\n", tics;
  for (size_t j = 0; j < bars.size(); ++j) {
    double top = 0.0, bottom = 0.0;
    for (const EnergyShare& share : bars[j]) {
      const double value = share.energy / unit.si;
      const double from = value >= 0 ? top : bottom + value;
      const double to = value >= 0 ? top + value : bottom;
      (value >= 0 ? top : bottom) += value;
      rows[share.name] += Format("%zu %.10g %.10g %.10g %.10g %.10g %.10g\n", j, 0.5 * (from + to),
                                 j - kHalfWidth, j + kHalfWidth, from, to, value);
    }
    totals += Format("%zu %.10g\n", j, solutions[j]->energy_total() / unit.si);
    tics += Format("%s\"alpha = %s\" %zu", j == 0 ? "" : ", ",
                   AlphaLabel(solutions[j]->scenario.alpha).c_str(), j);
  }
  std::string text;
  for (size_t i = 0; i < names.size(); ++i)
    text += Format("$share%zu << EOD\n", i) + rows[names[i]] + "EOD\n";
  text += totals + "EOD\n";
  text += "set xtics (" + tics + ")\n";
  text += Format("set xrange [-0.6:%.10g]\n", bars.size() - 0.4);
  text += Format("set ylabel \"grid energy by part [%s]\"\n", unit.name);
  text += "set key outside right top vertical\nset xzeroaxis lt -1\n";
  std::string plot = "plot ";
  for (size_t i = 0; i < names.size(); ++i) {
    plot += Format("%s$share%zu using 1:2:3:4:5:6 with boxxyerror fillstyle solid 0.85 "
                   "border lc rgb \"#444444\" fillcolor rgb \"%s\" title \"%s\"",
                   i == 0 ? "" : ", \\\n     ", i, SeriesColour(i), names[i].c_str());
  }
  plot += ", \\\n     $total using 1:2 with points pt 9 ps 2 lc rgb \"#000000\" "
          "title \"what the grid delivers\"";
  return text + plot + "\n";
}

}  // namespace stsopt::report
