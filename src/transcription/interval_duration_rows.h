// discretization.max_interval_periods, the resolution bound of the collocation: no interval of
// any phase may last longer than that share of the payload's sway period there,
// 2 pi sqrt(l / g) with l the rope at the interval's middle. A slow, energy-heavy optimum (at
// crane scale without an `objective` block) otherwise stretches its intervals over whole sway
// periods, where the polynomials cannot follow the pendulum and the NLP finds moves the crane
// cannot make (the verification then refuses them as under-resolved). With the bound the NLP is
// a resolved discretization at every alpha; where it binds, the grid, not the crane, limits how
// slow the move is, and the solve reports it (Solution::intervals_at_resolution_bound).
#pragma once

#include <memory>

#include "transcription/phase_stages.h"
#include "transcription/point_function.h"

namespace stsopt::transcription {

class CollocationProblem;

// t(end) - t(start) - share 2 pi sqrt(l(middle) / g) <= 0, one row per interval (added at its
// start). Only built with a bound (resolution_bound.h: the scenario's or the automatic one).
class IntervalDurationRows final : public PhaseRowFamily {
 public:
  IntervalDurationRows(const Scenario& scenario, const PhaseStages& stages,
                       const CharacteristicScales& units);
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  std::unique_ptr<PointFunction> excess_;
  double row_scale_;
};

// The move intervals (all phases) that last at least 99 % of their bound at the NLP point x;
// 0 without the bound.
int IntervalsAtDurationBound(const CollocationProblem& problem, const double* x);

}  // namespace stsopt::transcription
