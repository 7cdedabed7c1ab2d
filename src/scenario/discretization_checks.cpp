// The discretization: sizes, grid, phases and the resolution bound.
#include <string>

#include "checks.h"
#include "util/format.h"
#include "validation_messages.h"

namespace stsopt::scenario_checks {

using validation::ComputedNumber;
using validation::Fail;
using validation::FormatNumber;
using validation::Got;

bool DiscretizationIsValid(const Scenario& s, std::string* error) {
  if (s.discretization.intervals < 2 || s.discretization.intervals > kMaxIntervals) {
    return Fail(error, "discretization.intervals: must be in 2.." + std::to_string(kMaxIntervals) +
                           " (got " + std::to_string(s.discretization.intervals) + ")");
  }
  if (s.discretization.degree < 1 || s.discretization.degree > kMaxDegree) {
    return Fail(error, "discretization.degree: must be in 1.." + std::to_string(kMaxDegree) +
                           " (got " + std::to_string(s.discretization.degree) + ")");
  }
  if (s.discretization.aux_degree < 0 || s.discretization.aux_degree > kMaxAuxDegree) {
    return Fail(error, "discretization.aux_degree: must be in 0.." + std::to_string(kMaxAuxDegree) +
                           " (got " + std::to_string(s.discretization.aux_degree) + ")");
  }

  if (s.discretization.grid != kUniformGrid && s.discretization.grid != kGradedGrid) {
    return Fail(error, "discretization.grid: unknown grid \"" + s.discretization.grid +
                           "\" (expected \"uniform\" or \"graded\")");
  }
  if (s.discretization.grading < 0 || s.discretization.grading > 1) {
    return Fail(error, "discretization.grading: must be in [0, 1] (0 uniform, 1 full cosine)" +
                           Got(s.discretization.grading));
  }

  if (s.discretization.phases != kTimedEndsPhases && s.discretization.phases != kSpatialPhases) {
    return Fail(error, "discretization.phases: unknown phases \"" + s.discretization.phases +
                           "\" (expected \"timed_ends\" or \"spatial\")");
  }
  if (s.discretization.time_intervals < 1 || s.discretization.time_intervals > kMaxTimeIntervals) {
    return Fail(error, "discretization.time_intervals: must be in 1.." +
                           std::to_string(kMaxTimeIntervals) + " (got " +
                           std::to_string(s.discretization.time_intervals) + ")");
  }
  if (s.discretization.max_interval_periods &&
      !(*s.discretization.max_interval_periods > 0 &&
        *s.discretization.max_interval_periods <= kMaxIntervalPeriods)) {
    return Fail(error, util::Format("discretization.max_interval_periods: must be in (0, %g] "
                                    "sway periods (more would let through plans the "
                                    "verification refuses as under-resolved)",
                                    kMaxIntervalPeriods) +
                           Got(*s.discretization.max_interval_periods));
  }
  if (s.discretization.phases == kTimedEndsPhases && s.discretization.intervals < 4) {
    return Fail(error,
                "discretization.intervals: must be >= 4 with \"phases\": \"timed_ends\" "
                "(a time phase at each end and the spatial phase between; got " +
                    std::to_string(s.discretization.intervals) + ")");
  }
  return true;
}

}  // namespace stsopt::scenario_checks
