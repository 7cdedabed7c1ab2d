#include "transcription/interval_duration_rows.h"

#include <cmath>
#include <limits>

#include "transcription/collocation_problem.h"

namespace stsopt::transcription {
namespace {

// The longest an interval may last is this times sqrt(l).
double LongestPerSqrtRope(const Scenario& scenario) {
  return *scenario.discretization.max_interval_periods * 2.0 * M_PI /
         std::sqrt(scenario.crane.gravity);
}

// [duration, l] -> duration - c sqrt(l), c = LongestPerSqrtRope.
struct DurationExcess {
  static constexpr int kInputs = 2;
  static constexpr int kOutputs = 1;
  double longest_per_sqrt_rope;
  template <class T>
  void operator()(const T* in, T* out) const {
    using std::sqrt;
    out[0] = in[0] - longest_per_sqrt_rope * sqrt(in[1]);
  }
};

}  // namespace

IntervalDurationRows::IntervalDurationRows(const Scenario& scenario, const PhaseStages& stages,
                                           const CharacteristicScales& units)
    : PhaseRowFamily(scenario, stages, units),
      excess_(MakePointFunction(DurationExcess{LongestPerSqrtRope(scenario)})),
      row_scale_(units.time / scenario.discretization.intervals) {}

void IntervalDurationRows::AddRows(int interval, double tau, TermAssembly* rows) {
  if (tau != 0.0) return;
  LinearCombination duration = stages_.StateCombination(interval, 1.0, model::kTime);
  for (const auto& [variable, weight] : stages_.StateCombination(interval, 0.0, model::kTime))
    duration.emplace_back(variable, -weight);
  Term excess;
  excess.function = excess_.get();
  excess.inputs = {duration, stages_.StateCombination(interval, 0.5, model::kSpatialRope)};
  excess.rows = {{{rows->AddRow(-std::numeric_limits<double>::infinity(), 0.0, row_scale_), 1.0}}};
  rows->AddTerm(std::move(excess));
}

int IntervalsAtDurationBound(const CollocationProblem& problem, const double* x) {
  if (!problem.scenario().discretization.max_interval_periods) return 0;
  const double longest_per_sqrt_rope = LongestPerSqrtRope(problem.scenario());
  int at_bound = 0;
  double start[kNumTimePhaseStates], middle[kNumTimePhaseStates], end[kNumTimePhaseStates];
  for (int k = 0; k < problem.num_move_intervals(); ++k) {
    problem.MoveStateAt(x, k, 0.0, start);
    problem.MoveStateAt(x, k, 0.5, middle);
    problem.MoveStateAt(x, k, 1.0, end);
    const double longest = longest_per_sqrt_rope * std::sqrt(middle[model::kSpatialRope]);
    if (end[model::kTime] - start[model::kTime] >= 0.99 * longest) ++at_bound;
  }
  return at_bound;
}

}  // namespace stsopt::transcription
