// The integration loop both replays share: Dormand-Prince 5(4) over each input interval,
// restarted at every switch time and stopping exactly on the interval's uniform sample times.
// The open-loop replay integrates the crane's 8 states, the drive replay those and the two
// speed-loop integrators; only the system and the state type differ.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <boost/numeric/odeint.hpp>

#include "stsopt/verify.h"
#include "util/format.h"
#include "verify/replay_sampling.h"

namespace stsopt {

// Generous: the paper replay takes a few thousand steps; this only stops a runaway.
inline constexpr int kMaxReplaySteps = 5000000;

// Checks what every replay needs of its switch times and options; on failure sets
// replay->failure and returns false.
inline bool CheckReplaySetup(const std::vector<double>& switch_times, size_t inputs,
                             const ReplayOptions& options, Replay* replay) {
  using util::Format;
  if (inputs == 0 || switch_times.size() != inputs + 1) {
    replay->failure = Format("need one switch time more than inputs (got %zu switch times, %zu "
                             "inputs)", switch_times.size(), inputs);
    return false;
  }
  for (size_t k = 0; k < switch_times.size(); ++k) {
    if (!std::isfinite(switch_times[k]) || (k > 0 && switch_times[k] < switch_times[k - 1])) {
      replay->failure = Format("switch time %zu (%g) is not finite or decreases", k,
                               switch_times[k]);
      return false;
    }
  }
  if (options.samples_per_interval < 1 || !(options.absolute_tolerance > 0.0) ||
      !(options.relative_tolerance > 0.0)) {
    replay->failure = "replay options: need samples_per_interval >= 1 and tolerances > 0";
    return false;
  }
  return true;
}

// Integrates `system` (an odeint system that also has SetInterval(k), called before interval k
// is integrated) over every interval of switch_times from *state. record(t, interval, on_grid)
// is called at each interval's start, after every accepted step and at its end, with *state at
// t. Fills replay->steps, ->failure and ->completed.
template <class State, class System, class Record>
void IntegrateIntervals(System& system, State* state, const std::vector<double>& switch_times,
                        const ReplayOptions& options, Replay* replay, Record&& record) {
  namespace odeint = boost::numeric::odeint;
  using util::Format;
  auto stepper = odeint::make_controlled<odeint::runge_kutta_dopri5<State>>(
      options.absolute_tolerance, options.relative_tolerance);
  const int per_interval = options.samples_per_interval;
  const double total = switch_times.back() - switch_times.front();
  double free_step = total > 0.0 ? 1e-3 * total : 1e-3;  // the controller corrects it at once
  double t = switch_times.front();
  for (size_t k = 0; k + 1 < switch_times.size(); ++k) {
    const int interval = static_cast<int>(k);
    const double begin = switch_times[k], end = switch_times[k + 1];
    system.SetInterval(interval);
    // dopri5 reuses its last derivative as the next step's first stage (FSAL); that derivative
    // belongs to the old inputs, so it must be recomputed.
    stepper.reset();
    t = begin;
    record(t, interval, true);
    if (end == begin) {
      record(t, interval, true);
      continue;
    }
    auto try_step = [&](double& at, double& step) {
      return stepper.try_step(system, *state, at, step) == odeint::success;
    };
    std::string failure;
    auto visit = [&](bool on_grid) {
      if (++replay->steps > kMaxReplaySteps) {
        failure = Format("more than %d steps by t = %.6g s", kMaxReplaySteps, t);
      } else if (!std::all_of(state->begin(), state->end(),
                              [](double v) { return std::isfinite(v); })) {
        failure = Format("the state became non-finite at t = %.6g s", t);
      } else {
        record(t, interval, on_grid);
        return true;
      }
      return false;
    };
    const SampleWalk walk =
        WalkSampleTimes(begin, end, per_interval, &t, &free_step, try_step, visit);
    if (walk == SampleWalk::kStepUnderflow)
      failure = Format("step size underflow at t = %.6g s", t);
    if (walk != SampleWalk::kDone) {
      replay->failure = failure;
      return;
    }
  }
  replay->completed = true;
}

}  // namespace stsopt
