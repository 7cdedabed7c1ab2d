#include "transcription/time_phase_rows.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "transcription/phase_plan.h"
#include "transcription/phase_scales.h"
#include "transcription/state_bounds.h"

namespace stsopt::transcription {
namespace {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;
constexpr double kInf = std::numeric_limits<double>::infinity();

// [h, state (11), inputs (2), z (2)] -> h f: the time model's rates over an interval of
// duration h, in the order of the time phase's states.
struct TimeRatesFunction {
  static constexpr int kInputs = 1 + kNumTimePhaseStates + kNumInputs + kNumDrives;
  static constexpr int kOutputs = kNumTimePhaseStates;
  CraneParameters crane;
  template <class T>
  void operator()(const T* in, T* out) const {
    const T* s = in + 1;
    const T* u = s + kNumTimePhaseStates;
    const T* z = u + kNumInputs;
    T f[kNumSpatialStates];
    model::SpatialRightSide(crane, s, u, z, f);  // f[kTime] = dt/dt = 1
    for (int i = 0; i < kNumSpatialStates; ++i) out[i] = in[0] * f[i];
    out[kTimePosition] = in[0] * s[model::kSpatialSpeed];
  }
};

}  // namespace

void TimeStateBounds(const Limits& limits, const TimeWindow& window, int component,
                     double* lower, double* upper) {
  if (component == kTimePosition) {
    const double slack = kWindowSlack * (window.to - window.from);
    *lower = window.from - slack;
    *upper = window.to + slack;
    return;
  }
  if (window.trolley_held && (component == model::kSpatialSpeed ||
                              component == model::kSpatialSway ||
                              component == model::kSpatialSwayRate)) {
    *lower = *upper = 0.0;
    return;
  }
  StateBounds(limits, window.max_depth, component, lower, upper);
  // In time x_p need not rise: next to rest the payload may swing back by a hair (the spatial
  // phase's dx_p >= 0 is there because x_p is its coordinate). Bounded below, the d >= 2
  // polynomials find a worse local optimum (phase_plan.h, kWindowSlack).
  if (component == model::kSpatialSpeed) *lower = -kInf;
}

void SetTimeNodeBounds(const Scenario& scenario, const TimeStages& stages,
                       std::vector<double>* lower, std::vector<double>* upper) {
  const VariableLayout& layout = stages.layout();
  const Limits limits = PlanLimits(scenario);
  for (int k = 0; k < layout.intervals(); ++k) {
    (*lower)[layout.input(k, model::kTrolleyForce)] = limits.trolley_force.min;
    (*upper)[layout.input(k, model::kTrolleyForce)] = limits.trolley_force.max;
    (*lower)[layout.input(k, model::kHoistForce)] = limits.hoist_force.min;
    (*upper)[layout.input(k, model::kHoistForce)] = limits.hoist_force.max;
    (*lower)[layout.duration(k)] = 0.0;
    if (stages.trolley_held()) {
      // The trolley stays put with the rope straight down (time_stages.h).
      (*lower)[layout.input(k, model::kTrolleyForce)] = 0.0;
      (*upper)[layout.input(k, model::kTrolleyForce)] = 0.0;
      for (int m = 0; m < layout.aux_size(); ++m)
        (*lower)[layout.aux(k, model::kTrolleyDrive, m)] =
            (*upper)[layout.aux(k, model::kTrolleyDrive, m)] = 0.0;
    }
  }
  for (int node = 0; node < layout.num_nodes(); ++node)
    for (int i = 0; i < kNumTimePhaseStates; ++i)
      TimeStateBounds(limits, stages.window(), i, &(*lower)[layout.state(node, i)],
                      &(*upper)[layout.state(node, i)]);
}

TimeCollocationDefects::TimeCollocationDefects(const Scenario& scenario, const TimeStages& stages,
                                               const CharacteristicScales& units)
    : stages_(stages), units_(units), rate_(MakePointFunction(TimeRatesFunction{scenario.crane})) {}

void TimeCollocationDefects::AddRows(int interval, double tau, TermAssembly* assembly) {
  Term rate;
  rate.function = rate_.get();
  rate.inputs.push_back(stages_.DurationCombination(interval));
  for (int i = 0; i < kNumTimePhaseStates; ++i)
    rate.inputs.push_back(stages_.StateCombination(interval, tau, i));
  for (int i = 0; i < kNumInputs; ++i) rate.inputs.push_back(stages_.InputCombination(interval, i));
  for (int d = 0; d < kNumDrives; ++d)
    rate.inputs.push_back(stages_.AuxCombination(interval, tau, d));
  for (int i = 0; i < kNumTimePhaseStates; ++i) {
    if (stages_.Held(i)) {  // 0 = 0 at every point: its output feeds no row
      rate.rows.emplace_back();
      continue;
    }
    // Scaled like the spatial rows: by the state's size over the whole move.
    const int row = assembly->AddRow(0.0, 0.0, TimeStateScale(units_, i));
    assembly->AddLinear(row, stages_.UnitSlopeCombination(interval, tau, i), 1.0);
    rate.rows.push_back({{row, -1.0}});
  }
  assembly->AddTerm(std::move(rate));
}

void EqualDurationRows::AddRows(int interval, double, TermAssembly* rows) {
  if (interval + 1 >= stages_.intervals()) return;
  const int row = rows->AddRow(0.0, 0.0, units_.time / stages_.intervals());
  rows->AddLinear(row, stages_.DurationCombination(interval), 1.0);
  rows->AddLinear(row, stages_.DurationCombination(interval + 1), -1.0);
}

void TimeBoundRows::AddRows(int interval, double tau, TermAssembly* rows) {
  const Limits limits = PlanLimits(scenario_);
  for (int i = 0; i < kNumTimePhaseStates; ++i) {
    double lo, hi;
    TimeStateBounds(limits, stages_.window(), i, &lo, &hi);
    if (lo == -kInf && hi == kInf) continue;
    const LinearCombination c = stages_.StateCombination(interval, tau, i);
    double implied_lo, implied_hi;
    ImpliedRange(c, lower_, upper_, &implied_lo, &implied_hi);
    if (implied_lo >= lo && implied_hi <= hi) continue;
    rows->AddLinear(rows->AddRow(lo, hi, TimeStateScale(units_, i)), c, 1.0);
  }
}

void AddJunctionRows(const VariableLayout& from, int from_node, const VariableLayout& to,
                     int to_node, const CharacteristicScales& units, TermAssembly* rows) {
  for (int i = 0; i < kNumSpatialStates; ++i) {
    const int row = rows->AddRow(0.0, 0.0, units.State(i));
    rows->AddLinear(row, {{from.state(from_node, i), 1.0}}, 1.0);
    rows->AddLinear(row, {{to.state(to_node, i), 1.0}}, -1.0);
  }
}

}  // namespace stsopt::transcription
