#include "verify/planned_trajectory.h"

#include <algorithm>
#include <cmath>

#include "model/crane_model.h"

namespace stsopt {
namespace {
using Problem = transcription::CollocationProblem;
}  // namespace

static_assert(int{model::kSpeed} == int{model::kSpatialSpeed} &&
                  int{model::kSwayRate} == int{model::kSpatialSwayRate},
              "past x_p and t, the time and the spatial states share their order");

double TrolleySpeedOf(const double* q) {
  using namespace model;
  return q[kSpeed] - std::sin(q[kSway]) * q[kRopeRate] -
         q[kRope] * std::cos(q[kSway]) * q[kSwayRate];
}

double TrolleyPositionOf(const double* q) {
  using namespace model;
  return q[kPosition] - q[kRope] * std::sin(q[kSway]);
}

PlannedTrajectory::PlannedTrajectory(const transcription::SolverFrame& frame,
                                     const transcription::CollocationProblem& problem,
                                     const double* x)
    : frame_(frame), problem_(problem), x_(x) {
  const int intervals = problem.num_move_intervals();
  switch_times_.resize(intervals + 1);
  forces_.resize(intervals);
  double state[transcription::kNumTimePhaseStates];
  for (int k = 0; k < intervals; ++k) {
    problem.MoveStateAt(x, k, 0.0, state);
    switch_times_[k] = state[model::kTime];
  }
  problem.MoveStateAt(x, intervals - 1, 1.0, state);
  switch_times_[intervals] = state[model::kTime];
  for (int k = 0; k < intervals; ++k) frame.InputsOf(problem, x, k, forces_[k].data());
  storage_powers_.assign(intervals, {0.0, 0.0});
  if (const transcription::StorageLayout* store = problem.storage()) {
    for (int k = 0; k < intervals; ++k)
      storage_powers_[k] = {x[store->charge(k)], x[store->discharge(k)]};
  }
}

double PlannedTrajectory::TauAt(int interval, double t) const {
  const double begin = switch_times_[interval], end = switch_times_[interval + 1];
  if (!(end > begin) || t <= begin) return 0.0;
  if (t >= end) return 1.0;
  // A time phase's t is linear in tau: its rate h is the same at every collocation point.
  if (problem_.PhaseIntervalOf(interval).phase != Problem::kSpatialPhase)
    return (t - begin) / (end - begin);
  const int spatial = problem_.PhaseIntervalOf(interval).interval;
  const double h = problem_.grid()[spatial + 1] - problem_.grid()[spatial];
  double s[model::kNumSpatialStates], slope[model::kNumSpatialStates];
  // Newton on t(tau) = t, kept inside a bisection bracket: t(tau) rises from begin to end, and
  // is a straight line for degree 1, where the first guess is already the answer.
  double lo = 0.0, hi = 1.0, tau = (t - begin) / (end - begin);
  for (int iteration = 0; iteration < 60; ++iteration) {
    problem_.StateAt(x_, spatial, tau, s);
    const double residual = s[model::kTime] - t;
    if (std::fabs(residual) <= 1e-15 * std::max(1.0, std::fabs(t))) break;
    (residual < 0.0 ? lo : hi) = tau;
    problem_.StateSlopeAt(x_, spatial, tau, slope);
    const double rate = h * slope[model::kTime];  // dt/dtau
    double next = rate > 0.0 ? tau - residual / rate : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == tau) break;
    tau = next;
  }
  return tau;
}

std::array<double, kReplayStates> PlannedTrajectory::StateAt(int interval, double t) const {
  const double tau = TauAt(interval, t);
  double s[transcription::kNumTimePhaseStates];
  problem_.MoveStateAt(x_, interval, tau, s);
  std::array<double, kReplayStates> q{};
  // The spatial state is the time state with x_p replaced by t (and the energies appended).
  q[model::kPosition] = s[transcription::kTimePosition];
  for (int i = 1; i < kReplayStates; ++i) q[i] = s[i];
  // A mirrored move flips every signed horizontal quantity back (solver_frame.h).
  for (int i : {model::kPosition, model::kSpeed, model::kSway, model::kSwayRate})
    q[i] = frame_.ToScenario(q[i]);
  return q;
}

SpeedReference PlannedTrajectory::SpeedsAt(int interval, double t) const {
  // The speeds of the planned states, not the time derivative of the planned path: for degree
  // 1 the path is a straight line in t on each interval, so its derivative steps at every switch
  // time, while the state polynomials are continuous. The two agree at the collocation points.
  const std::array<double, kReplayStates> q = StateAt(interval, t);
  return {TrolleySpeedOf(q.data()), q[model::kRopeRate]};
}

}  // namespace stsopt
