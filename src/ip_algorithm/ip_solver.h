// Our own primal-dual interior point method (experimental, Backend::kStageIpm): IPOPT's
// algorithm (Waechter & Biegler 2006) in simplified form over the stagewise factorization of
// the NLP's KKT system (augmented_system.h). Bounds with bound multipliers, inequality rows
// through slacks (slack_form.h); the adaptive barrier rule, or the monotone one
// (barrier_update.h); the fraction-to-boundary rule; the filter line search with second-order
// corrections (line_search.h); inertia correction by delta_w / delta_c (inertia_correction.h). There is no
// restoration phase: where the line search would need one, the solve fails and says so.
#pragma once

#include "nlp/problem.h"
#include "nlp/solver_types.h"
#include "stsopt/solve.h"

namespace stsopt::ip_algorithm {

// The tolerance is on the scaled optimality error E_0; never_monotone_barrier is not honoured.
struct IpSettings : nlp::SolverSettings {
  double mu_init = 0.1;
  // The adaptive barrier rule (barrier_update.h) rather than the monotone one.
  bool adaptive_barrier = true;
  // The start's least distance to a bound, relative to max(1, |bound|) (IPOPT's bound_push,
  // as our IPOPT settings have it), and to the bound range (bound_frac).
  double bound_push = 1e-4, bound_fraction = 1e-2;
  // The same for a primal-dual warm start, and the least bound multiplier it starts with
  // (IPOPT's warm_start_bound_push, _bound_frac, _mult_bound_push, as our IPOPT settings).
  double warm_start_push = 1e-6, warm_start_fraction = 1e-9;
  double warm_start_multiplier_push = 1e-6;
};

struct IpResult : nlp::SolverResult {
  int factorizations = 0;            // of the KKT matrix, inertia corrections included
  int second_order_corrections = 0;  // line-search steps taken as a second-order correction
  int singular_iterations = 0;       // iterations whose KKT matrix needed delta_c > 0
};

// `warm_start`: its x (of the problem's size) is the starting point; with all three multiplier
// arrays a primal-dual one (mu from its complementarity), with none the primal point alone
// (multipliers estimated, mu from mu_init); some but not all is kInvalidInput.
IpResult SolveWithStageIpm(const nlp::Problem& problem, const IpSettings& settings,
                           const NlpIterate* warm_start);

}  // namespace stsopt::ip_algorithm
