// How far the payload stays below the stack tops: along a replay's samples, and along the
// collocation polynomials of an NLP point.
#pragma once

#include <limits>
#include <vector>

#include "stsopt/scenario.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"

namespace stsopt {

// The smallest clearance (Scenario::MaxDepthAt - depth) offered, where and when.
struct Clearance {
  double value = std::numeric_limits<double>::infinity(), x = 0.0, t = 0.0;
  void Offer(double candidate, double at_x, double at_t) {
    if (candidate < value) {
      value = candidate;
      x = at_x;
      t = at_t;
    }
  }
};

// A box set down on a stack top (or picked up from one) ends its plan exactly on that top, so a
// replay's tracking error of either sign puts it on or a hair into the stack: that is a landing,
// judged by the end-depth error, not a collision. The allowance is kLandingShare of
// max(travel, rail height): 4 mm on post-panamax-discharge, 0.1 mm on paper, inside the issue's
// 1 cm / 1 mm end-depth bars.
inline constexpr double kLandingShare = 1e-4;
double LandingAllowance(const Scenario& scenario);

// Clearance at every sample, and exactly where the payload crosses a stack edge between two
// samples: the profile steps there, and on the edge itself the higher stack counts, so the
// worst point can fall between samples however dense they are. Within LandingAllowance of a
// rest point's depth, over a stack whose top is that depth (to the same allowance), entering the
// stack by at most that much counts as touching it (clearance 0); deeper, or anywhere else, the
// true clearance counts.
Clearance ReplayClearance(const Scenario& scenario, const std::vector<ReplaySample>& samples);

// Samples the state polynomial of every interval at `samples` + 1 points, and exactly at every
// stack edge inside an interval. `problem` is built from `scenario`, x is its NLP point.
Clearance PolynomialClearance(const Scenario& scenario,
                              const transcription::CollocationProblem& problem, const double* x,
                              int samples);

}  // namespace stsopt
