// The collocation solution read as functions of time, for the drive replay's speed references
// and for measuring how far a replay strays from the plan. t(x_p) is a state of the plan, so
// the plan at time t is its polynomials at the x_p where t(x_p) = t. Everything it returns is in
// the scenario's frame, like the replays it is compared with (solver_frame.h).
#pragma once

#include <array>
#include <vector>

#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"

namespace stsopt {

// dx_T/dt = dx_p - sin(theta) dl - l cos(theta) dtheta of a time-domain state.
double TrolleySpeedOf(const double* time_state);
// x_T = x_p - l sin(theta).
double TrolleyPositionOf(const double* time_state);

class PlannedTrajectory {
 public:
  // Keeps references to all three: they must outlive it. `problem` is built from
  // frame.scenario(), and x is its (solver-frame) NLP point.
  PlannedTrajectory(const transcription::SolverFrame& frame,
                    const transcription::CollocationProblem& problem, const double* x);

  // The plan's switch times (every interval end of every phase, in time order: t_k = t(x_k) in
  // the spatial phase) and its piecewise-constant forces {F_T, F_H}; an interval is a move
  // interval of CollocationProblem.
  const std::vector<double>& switch_times() const { return switch_times_; }
  const std::vector<std::array<double, 2>>& forces() const { return forces_; }
  // The DC-bus store's planned {charging, discharging} bus power per interval [W] (all 0
  // without drives.storage): a schedule in time, which the replays keep whatever the crane
  // does.
  const std::vector<std::array<double, 2>>& storage_powers() const { return storage_powers_; }

  // The planned time-domain state (x_p, dx_p, y_p, dy_p, l, dl, theta, dtheta) at time t of
  // `interval`, t clamped into the interval's time span.
  std::array<double, kReplayStates> StateAt(int interval, double t) const;
  SpeedReference SpeedsAt(int interval, double t) const;

 private:
  // The unit coordinate where the interval's time polynomial reaches t.
  double TauAt(int interval, double t) const;

  const transcription::SolverFrame& frame_;
  const transcription::CollocationProblem& problem_;
  const double* x_;
  std::vector<double> switch_times_;
  std::vector<std::array<double, 2>> forces_;
  std::vector<std::array<double, 2>> storage_powers_;
};

}  // namespace stsopt
