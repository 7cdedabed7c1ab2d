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

// Clearance at every sample, and exactly where the payload crosses a stack edge between two
// samples: the profile steps there, and on the edge itself the higher stack counts, so the
// worst point can fall between samples however dense they are.
Clearance ReplayClearance(const Scenario& scenario, const std::vector<ReplaySample>& samples);

// Samples the state polynomial of every interval at `samples` + 1 points, and exactly at every
// stack edge inside an interval. `problem` is built from `scenario`, x is its NLP point.
Clearance PolynomialClearance(const Scenario& scenario,
                              const transcription::CollocationProblem& problem, const double* x,
                              int samples);

}  // namespace stsopt
