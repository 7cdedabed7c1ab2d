#include "stsopt/scenario.h"

#include <algorithm>
#include <string>

#include "scenario/checks.h"
#include "util/format.h"

namespace stsopt {

bool Scenario::IsValid(std::string* error) const {
  using namespace scenario_checks;
  return NumbersAreFinite(*this, error) && ModelIsValid(*this, error) &&
         DiscretizationIsValid(*this, error) && TravelAndStacksAreValid(*this, error) &&
         LimitsAreValid(*this, error) && RestPointsAreValid(*this, error) &&
         StacksLeaveAPassage(*this, error);
}

double Scenario::StackHeightAt(double x) const {
  // Stacks are closed intervals, so on a shared edge both match and the higher one wins.
  double height = 0.0;
  bool found = false;
  for (const Stack& stack : stacks) {
    if (x >= stack.from && x <= stack.to) {
      height = found ? std::max(height, stack.height) : stack.height;
      found = true;
    }
  }
  return height;
}

double AlphaForPrices(const ObjectiveScales& scales, double price_per_second,
                      double price_per_joule) {
  const double time_weight = price_per_second * scales.time_scale;
  return time_weight / (time_weight + price_per_joule * scales.energy_scale);
}

Discretization DefaultDiscretization(const std::string& phases) {
  Discretization discretization;
  discretization.phases = phases;
  if (phases == kSpatialPhases) {
    discretization.intervals = 100;
    discretization.degree = 1;
  }
  return discretization;
}

void SwitchPhases(Discretization* discretization, const std::string& phases) {
  if (phases != discretization->phases) *discretization = DefaultDiscretization(phases);
}

std::string DiscretizationLabel(const Discretization& d) {
  const std::string phases =
      d.phases == kTimedEndsPhases
          ? util::Format("timed ends (%d time intervals per end)", d.time_intervals)
          : std::string(d.phases == kSpatialPhases ? "spatial phase" : d.phases);
  const std::string grid = d.grid == kGradedGrid
                               ? util::Format("graded grid (grading %.3g)", d.grading)
                               : d.grid + " grid";
  const std::string bound =
      d.max_interval_periods
          ? util::Format(", intervals <= %.3g sway periods", *d.max_interval_periods)
          : "";
  return util::Format("%s, N %d, degree %d, aux_degree %d, %s%s", phases.c_str(), d.intervals,
                      d.degree, d.aux_degree, grid.c_str(), bound.c_str());
}

Scenario PaperScenario(const std::string& phases) {
  Scenario s;
  s.name = "paper";
  s.discretization = DefaultDiscretization(phases);
  s.stacks = {{0.0, 0.1, 0.30}, {0.1, 0.3, 0.35}, {0.3, 0.5, 0.40},
              {0.5, 0.7, 0.50}, {0.7, 0.9, 0.55}, {0.9, 1.0, 0.30}};
  return s;
}

}  // namespace stsopt
