// The step loop of one replay interval, kept apart from the integrator so that a test can drive
// it with steps of its own choosing (the rounding case below needs exact control of the steps).
#pragma once

#include <algorithm>
#include <cmath>

namespace stsopt {

enum class SampleWalk { kDone, kStopped, kStepUnderflow };

// Advances *t from `begin` to `end` through the `per_interval` uniform sample times of
// [begin, end], landing exactly on each. try_step(t, step) attempts one step of `step` from t
// and returns whether it was accepted; when it is, it advances t; either way it leaves its
// proposal for the next step in `step`. visit(on_grid) is called after every accepted step,
// on_grid when *t is one of the uniform sample times; it returns false to stop the walk.
// *free_step, the proposal for a step not cut short, carries over from one call to the next.
template <class TryStep, class Visit>
SampleWalk WalkSampleTimes(double begin, double end, int per_interval, double* t,
                           double* free_step, TryStep&& try_step, Visit&& visit) {
  *t = begin;
  for (int j = 1; j <= per_interval; ++j) {
    const double target = j == per_interval ? end : begin + (end - begin) * j / per_interval;
    while (*t < target) {
      const bool sized_to_reach = target - *t <= *free_step;
      double step = sized_to_reach ? target - *t : *free_step;
      if (!try_step(*t, step)) {
        *free_step = step;  // the controller's smaller proposal
        if (step < 1e-14 * std::max(1.0, std::fabs(*t))) return SampleWalk::kStepUnderflow;
        continue;
      }
      if (!sized_to_reach) *free_step = step;  // a full step's proposal is the next one's
      // A step sized to stop short can still round onto the target (t + step == target in
      // floating point; beyond it only by rounding). That is the sample time too, or the loop
      // would leave without an on-grid sample and Simpson's spacing would be wrong.
      const bool on_target = *t >= target;
      if (on_target) *t = target;  // exactly, not within rounding
      if (!visit(on_target)) return SampleWalk::kStopped;
    }
  }
  return SampleWalk::kDone;
}

}  // namespace stsopt
