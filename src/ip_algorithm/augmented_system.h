// The Newton system of the barrier problem, factored stage by stage (linear_solver::StageLdlt).
// In w = (x, s) and the constraint multipliers y the system is
//   [ W + Sigma_x + delta_w       0              J_E^T   J_I^T ] [dx ]     [r_x]
//   [ 0                    Sigma_s + delta_w       0      -I   ] [ds ]  = -[r_s]
//   [ J_E                         0           -delta_c     0   ] [dy_E]    [c_E]
//   [ J_I                        -I               0   -delta_c ] [dy_I]    [c_I]
// The slacks are eliminated first (their block is diagonal and positive, so the inertia is
// unchanged): ds = q (dy_I - r_s), q = 1 / (Sigma_s + delta_w), leaving in (x, y)
//   [ W + Sigma_x + delta_w   J^T ] [dx]     [ r_x           ]
//   [ J                      -D   ] [dy] = - [ c + (q r_s)_I ],  D = delta_c + q (inequalities).
// That matrix (n + m rows) has the NLP's stage structure: variable i and row j go to their
// stages (nlp::StageStructure), so it is factored in stage order, and its inertia must be
// (n, m, 0) for the step to be a descent direction of the barrier problem. A fixed variable
// has 1 on its diagonal and no other entry, so dx_i = 0 and it counts as one positive.
#pragma once

#include <string>
#include <vector>

#include "ip_algorithm/ip_iterate.h"
#include "ip_algorithm/slack_form.h"
#include "linear_solver/stage_ldlt.h"
#include "linear_solver/symmetric_matrix.h"
#include "nlp/problem.h"

namespace stsopt::ip_algorithm {

class AugmentedSystem {
 public:
  // False (and `error`) when the problem declares no stage structure or its pattern breaks it.
  bool Initialize(const nlp::Problem& problem, const SlackForm& form, std::string* error);

  // Assembles and factors the matrix: `hessian` and `jacobian` in the problem's patterns,
  // `sigma` per entry of w (the bound terms z / slack).
  linear_solver::StageFactorResult Factor(const double* hessian, const double* jacobian,
                                          const double* sigma, double delta_w, double delta_c);
  // The step for the residuals r_w (per entry of w) and c (per row), with the factors of the
  // last Factor: dw per entry of w, dy per row.
  linear_solver::SolveReport Solve(const double* r_w, const double* c, double* dw,
                                   double* dy) const;

  int expected_positive() const { return form_.num_variables; }
  int expected_negative() const { return form_.num_rows; }

 private:
  SlackForm form_;
  int hessian_count_ = 0, jacobian_count_ = 0;
  std::vector<int> hessian_rows_, hessian_cols_, jacobian_cols_;
  linear_solver::SymmetricMatrix matrix_;
  linear_solver::StageLdlt ldlt_;
  std::vector<double> values_;
  std::vector<double> slack_q_;  // q per slack, of the last Factor
  mutable std::vector<double> rhs_;
};

// The rest of the primal-dual Newton system, around the reduced one above. `form` is the
// solver's own (its bounds move off tiny slacks), not the copy the system keeps.
// Sigma per entry of w: z_L / (w - l) + z_U / (u - w), the bound terms of the matrix.
void BoundTerms(const SlackForm& form, const IpIterate& iterate, std::vector<double>* sigma);
// r_w = grad phi_mu + J^T y: the Lagrangian's gradient (per entry of w) with mu / slack in place
// of the bound multipliers. A fixed variable has no bounds (SlackForm::HasLower), so no barrier
// term; the reduced system ignores its entry, as it takes no step.
void BarrierResidual(const SlackForm& form, const IpIterate& iterate,
                     const std::vector<double>& lagrangian, double mu, std::vector<double>* r_w);
// The bound multipliers' step that the reduced system leaves out, from the linearized
// complementarity z (w - l) = mu: dz_L = mu / (w - l) - z_L - z_L / (w - l) dw, and the upper
// bounds' alike (u - w, +dw). Entries without the bound are left as they are.
void BoundMultiplierStep(const SlackForm& form, const IpIterate& iterate,
                         const std::vector<double>& dw, double mu, std::vector<double>* dz_lower,
                         std::vector<double>* dz_upper);

}  // namespace stsopt::ip_algorithm
