#include "stsopt/objective_advice.h"

#include "transcription/move_scale.h"
#include "transcription/resolution_bound.h"
#include "util/format.h"

namespace stsopt {

using util::Format;

CharacteristicObjective CharacteristicObjectiveOf(const Scenario& scenario) {
  return transcription::MoveTimeAndEnergyOf(scenario);
}

namespace {

// Two significant digits, as a person writes the number into the file: 19, 9.8e+06.
std::string Rounded(double value) { return Format("%.2g", value); }

}  // namespace

std::string ObjectiveBlockFor(const Scenario& scenario) {
  const CharacteristicObjective c = CharacteristicObjectiveOf(scenario);
  return Format("\"objective\": {\"time_scale\": %s, \"energy_scale\": %s}",
                Rounded(c.time).c_str(), Rounded(c.energy).c_str());
}

std::vector<std::string> ObjectiveScaleWarning(const Scenario& scenario,
                                               const std::string& scenario_argument) {
  const transcription::RulingTerm ruling = transcription::RulingTermOf(scenario);
  if (ruling == transcription::RulingTerm::kNeither) return {};
  const CharacteristicObjective c = CharacteristicObjectiveOf(scenario);
  const double ratio = c.energy_per_time();  // in J/s: what one second weighs in joules
  const bool energy_rules = ruling == transcription::RulingTerm::kEnergy;
  // transcription/resolution_bound.h: such a move gets a resolution bound of its own.
  const std::string slow_move =
      transcription::HasAutomaticResolutionBound(scenario)
          ? Format("a slow move that saves joules, which the solve keeps resolved by bounding "
                   "every interval to %g sway periods (the grid then limits how slow it is)",
                   transcription::kAutomaticIntervalPeriods)
          : std::string(scenario.discretization.max_interval_periods
                            ? "a slow move that saves joules, as slow as "
                              "discretization.max_interval_periods lets the grid go"
                            : "a slow move that saves joules, with intervals too long to "
                              "resolve the sway");
  const std::string what =
      c.vertical_travel > 0.0
          ? "the payload's weight over the " + Rounded(c.vertical_travel) + " m the hoist travels"
          : std::string("the kinetic energy of crane and payload at the move's mean speed");
  return {
      Format("warning: %s has no `objective` block, so alpha prices 1 J against 1 s. A fast "
             "move here takes about %s s and moves about %s J (%s kWh: %s), so at alpha 0.5 "
             "%s outweighs %s about %s to 1, and the optimum is %s. Add the scenario's own "
             "scales to it:",
             scenario.name.c_str(), Rounded(c.time).c_str(), Rounded(c.energy).c_str(),
             Rounded(c.energy / 3.6e6).c_str(), what.c_str(),
             energy_rules ? "energy" : "time", energy_rules ? "time" : "energy",
             Rounded(energy_rules ? ratio : 1.0 / ratio).c_str(),
             energy_rules ? slow_move.c_str()
                          : "the fastest move, whatever its energy"),
      "  " + ObjectiveBlockFor(scenario),
      "and then choose alpha from what a crane hour and a kWh cost:",
      Format("  stsopt alpha %s --time-price PER_HOUR --energy-price PER_KWH",
             scenario_argument.c_str()),
  };
}

}  // namespace stsopt
