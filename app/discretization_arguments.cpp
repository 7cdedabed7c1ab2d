#include "discretization_arguments.h"

#include <string>

namespace stsopt::cli {

// Each option overrides the scenario's own `discretization` field, which in turn defaults to
// the paper's setting: the help says so, since "default 100" would be wrong for a scenario
// that sets its own N.
void DiscretizationArguments::AddTo(CLI::App* command) {
  // The defaults quoted are the library's own, so the help cannot drift from them.
  const Discretization timed = DefaultDiscretization(kTimedEndsPhases);
  const Discretization spatial = DefaultDiscretization(kSpatialPhases);
  auto text = [](int value) { return std::to_string(value); };
  command->add_option(
      "--phases", phases,
      "timed_ends (time-domain phases at both rest points around the spatial phase) or "
      "spatial (the paper's single phase in x_p). Switching kind starts from that kind's "
      "defaults (timed_ends: N " + text(timed.intervals) + ", degree " + text(timed.degree) +
          ", " + text(timed.time_intervals) + " time intervals; spatial: N " +
          text(spatial.intervals) + ", degree " + text(spatial.degree) +
          "), which the options beside it override (default: the scenario's, else " +
          Discretization{}.phases + ")");
  command->add_option("--intervals", intervals,
                      "Number N of grid intervals in x_p, 2.." + text(kMaxIntervals) +
                          " (default: the scenario's discretization.intervals, else " +
                          text(timed.intervals) + " with timed_ends and " +
                          text(spatial.intervals) + " with spatial)");
  command->add_option("--degree", degree,
                      "Legendre collocation points per interval, 1.." + text(kMaxDegree) +
                          " (default: the scenario's, else " + text(timed.degree) +
                          " with timed_ends and " + text(spatial.degree) + " with spatial)");
  command->add_option("--time-intervals", time_intervals,
                      "With timed_ends: intervals of each end's time grid, 1.." +
                          text(kMaxTimeIntervals) + " (default: the scenario's, else " +
                          text(timed.time_intervals) + ")");
  command->add_option("--aux-degree", aux_degree,
                      "Degree of the epigraph polynomials z_T, z_H per interval, 0..3 "
                      "(default: the scenario's, else 1, the paper's linear z; 0 is piecewise "
                      "constant)");
  command->add_option("--grid", grid,
                      "Grid in x_p: uniform (the paper's) or graded (intervals shrink toward "
                      "both rest points); default: the scenario's, else uniform");
  command->add_option("--grading", grading,
                      "For --grid graded: 0 uniform .. 1 full cosine (default: the scenario's, "
                      "else 0.5)");
  command->add_option("--max-interval-periods", max_interval_periods,
                      "The longest an interval may last, as a share of the sway period "
                      "2 pi sqrt(l/g), in (0, 1]; 0.5 keeps a slow, energy-heavy optimum "
                      "resolved (default: the scenario's discretization.max_interval_periods, "
                      "else no bound)");
}

bool DiscretizationArguments::ApplyTo(Scenario* scenario, std::string* error) const {
  Discretization& d = scenario->discretization;
  if (phases) SwitchPhases(&d, *phases);
  if (intervals) d.intervals = *intervals;
  if (degree) d.degree = *degree;
  if (aux_degree) d.aux_degree = *aux_degree;
  if (grid) d.grid = *grid;
  if (grading) d.grading = *grading;
  if (time_intervals) d.time_intervals = *time_intervals;
  if (max_interval_periods) d.max_interval_periods = *max_interval_periods;
  if (!scenario->IsValid(error)) return false;
  // A grading the grid ignores is a mistake, not a no-op.
  if (grading && d.grid != kGradedGrid) {
    *error = "--grading: applies to the graded grid only; add --grid graded";
    return false;
  }
  if (time_intervals && d.phases != kTimedEndsPhases) {
    *error = "--time-intervals: applies to \"phases\": \"timed_ends\" only; add --phases "
             "timed_ends";
    return false;
  }
  return true;
}

}  // namespace stsopt::cli
