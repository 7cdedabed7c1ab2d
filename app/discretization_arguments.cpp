#include "discretization_arguments.h"

namespace stsopt::cli {

// Each option overrides the scenario's own `discretization` field, which in turn defaults to
// the paper's setting: the help says so, since "default 100" would be wrong for a scenario
// that sets its own N.
void DiscretizationArguments::AddTo(CLI::App* command) {
  command->add_option("--intervals", intervals,
                      "Number N of grid intervals in x_p, >= 2 (default: the scenario's "
                      "discretization.intervals, 100 where it has none)");
  command->add_option("--degree", degree,
                      "Legendre collocation points per interval, 1..5 (default: the scenario's, "
                      "else 1)");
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
}

bool DiscretizationArguments::ApplyTo(Scenario* scenario, std::string* error) const {
  Discretization& d = scenario->discretization;
  if (intervals) d.intervals = *intervals;
  if (degree) d.degree = *degree;
  if (aux_degree) d.aux_degree = *aux_degree;
  if (grid) d.grid = *grid;
  if (grading) d.grading = *grading;
  if (!scenario->IsValid(error)) return false;
  // A grading the grid ignores is a mistake, not a no-op.
  if (grading && d.grid != kGradedGrid) {
    *error = "--grading: applies to the graded grid only; add --grid graded";
    return false;
  }
  return true;
}

}  // namespace stsopt::cli
