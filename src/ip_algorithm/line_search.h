// The backtracking filter line search of Waechter & Biegler 2006 (section 2.3, Algorithm A,
// steps ): from the fraction-to-boundary
// step alpha_max, halve alpha until the trial point is acceptable to the filter and either
//  - an f-type step (the switching condition holds and the point is nearly feasible,
//    theta <= theta_min): Armijo decrease of the barrier objective phi; or
//  - an h-type step: sufficient decrease of theta or of phi (then the filter is augmented).
// When the full step is rejected and it raised theta, up to 4 second-order corrections are
// tried first, each judged as the full step would be. Below alpha_min (where
// only the restoration phase, not built, could go on) it fails.
#pragma once

#include <functional>
#include <vector>

#include "ip_algorithm/filter.h"
#include "ip_algorithm/slack_form.h"

namespace stsopt::ip_algorithm {

struct LineSearchPoint {
  double theta = 0;  // ||c(w)||_1
  double phi = 0;    // the barrier objective
};

struct LineSearchInput {
  LineSearchPoint current;
  double directional_derivative = 0;  // grad phi^T dw
  double alpha_max = 1;
  double theta_max = 0, theta_min = 0;  // the largest theta accepted; the switching threshold
};

struct LineSearchOutcome {
  bool accepted = false;
  double alpha = 0;
  int trials = 0;
  bool filter_augmented = false;
  int correction = 0;  // the second-order correction taken (1..4), 0 for none
  bool tiny = false;   // SearchAlongStep: a tiny step, taken whole without the search
};

// `trial(alpha, &point)` evaluates w + alpha dw; false when the functions are not finite there.
// `correction(k, &point)` (may be empty) computes the k-th second-order correction from the
// last point evaluated and evaluates its step; false when it has none.
LineSearchOutcome FilterLineSearch(
    const LineSearchInput& input, Filter* filter,
    const std::function<bool(double alpha, LineSearchPoint* point)>& trial,
    const std::function<bool(int k, LineSearchPoint* point)>& correction = {});

// The barrier problem as the trial loop along a Newton step sees it.
class TrialPoints {
 public:
  virtual ~TrialPoints() = default;
  // theta and phi at w; false when the functions are not finite there.
  virtual bool EvaluateTrial(const std::vector<double>& w, LineSearchPoint* point) = 0;
  // c(w) (per row) of the last point evaluated.
  virtual const std::vector<double>& LastConstraints() const = 0;
  // The step (dw, dy) of the factored Newton system for its own r_w and the constraint
  // residual `c` in place of c(w).
  virtual void SolveForConstraints(const std::vector<double>& c, std::vector<double>* dw,
                                   std::vector<double>* dy) = 0;
};

// The Newton step the trial loop searches along, from w with c(w) = c.
struct SearchDirection {
  const std::vector<double>* w = nullptr;
  const std::vector<double>* c = nullptr;
  std::vector<double>* dw = nullptr;  // with dy: a second-order correction's, when one is taken
  std::vector<double>* dy = nullptr;
  double tau = 1;  // of the fraction-to-boundary rule, for a correction's step
};

// The trial loop of the interior point method: FilterLineSearch along w + alpha dw, its
// second-order corrections the step of c_soc = alpha c(w) + c(w_trial), then
// alpha_soc c_soc + c(w_soc) (Waechter & Biegler 2006, A-5.5 to ), each taken with its
// own fraction-to-boundary alpha_soc (then outcome.alpha). A tiny step (every |dw_i| below
// 10 eps (1 + |w_i|)) is taken whole, as IPOPT does: accepted when the functions are finite
// there. `w_trial` holds the point accepted, the last one evaluated. `print_trials`: one line
// per trial step on stderr.
LineSearchOutcome SearchAlongStep(const LineSearchInput& input, const SearchDirection& direction,
                                  const SlackForm& form, bool print_trials, Filter* filter,
                                  TrialPoints* points, std::vector<double>* w_trial);

}  // namespace stsopt::ip_algorithm
