// The parts of stage-ipm's Newton step around the reduced system (ip_algorithm/
// augmented_system.h): r_w against finite differences of the barrier function, the mean
// complementarity by hand, the bound multipliers' step against the linearized complementarity
// it must satisfy, and Sigma against that step's dependence on dw (the elimination the reduced
// system rests on).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ip_algorithm/augmented_system.h"
#include "ip_algorithm/ip_iterate.h"
#include "ip_algorithm/slack_form.h"

namespace stsopt::ip_algorithm {
namespace {

// w = (x0, x1, x2, s0): x0 in [-1, 2], x1 >= 0.5, x2 fixed at 3, the slack s0 <= 4. x2's bound
// multipliers, which the solver keeps at 0, are not 0 here, so that a term of them shows.
struct Point {
  SlackForm form;
  IpIterate iterate;
  Point() {
    form.num_variables = 3;
    form.num_rows = 1;
    form.slack_of_row = {0};
    form.row_of_slack = {0};
    form.equality_value = {0};
    form.fixed = {0, 0, 1};
    form.lower = {-1, 0.5, 3, -INFINITY};
    form.upper = {2, INFINITY, 3, 4};
    iterate.w = {0.25, 1.5, 3, 3.5};
    iterate.y = {0.7};
    iterate.z_lower = {0.3, 0.8, 0.9, 0};
    iterate.z_upper = {0.6, 0, 0.35, 0.2};
  }
};

constexpr double kMu = 0.05;
const std::vector<double> kObjectiveGradient = {1.5, -2, 0.4, 0};  // of a linear f; s has none

// phi_mu(w) = g^T w - mu sum log(distance to each bound); the fixed variable has no bounds in
// the barrier problem, so only its linear term.
double BarrierFunction(const Point& p, const std::vector<double>& w) {
  double phi = 0;
  for (int i = 0; i < p.form.size(); ++i) {
    phi += kObjectiveGradient[i] * w[i];
    if (p.form.HasLower(i)) phi -= kMu * std::log(w[i] - p.form.lower[i]);
    if (p.form.HasUpper(i)) phi -= kMu * std::log(p.form.upper[i] - w[i]);
  }
  return phi;
}

// With no constraint term (y's part of the Lagrangian gradient left out), r_w is grad phi_mu,
// the fixed variable's entry included: its multipliers cancel and no mu term is added.
TEST(IpNewtonStep, BarrierResidualIsTheBarrierFunctionsGradient) {
  const Point p;
  std::vector<double> lagrangian(4);
  for (int i = 0; i < 4; ++i)
    lagrangian[i] = kObjectiveGradient[i] - p.iterate.z_lower[i] + p.iterate.z_upper[i];
  std::vector<double> r_w(4, NAN);
  BarrierResidual(p.form, p.iterate, lagrangian, kMu, &r_w);
  const double h = 1e-6;
  for (int i = 0; i < 4; ++i) {
    std::vector<double> plus = p.iterate.w, minus = p.iterate.w;
    plus[i] += h;
    minus[i] -= h;
    const double difference = (BarrierFunction(p, plus) - BarrierFunction(p, minus)) / (2 * h);
    EXPECT_NEAR(r_w[i], difference, 1e-8) << "entry " << i;
  }
}

// The mean complementarity (where the barrier rule's fixed mode starts mu) is over the four
// bounds, (0.25 + 1) 0.3 + (2 - 0.25) 0.6 + (1.5 - 0.5) 0.8 + (4 - 3.5) 0.2 = 2.325, the fixed
// x2's multipliers left out.
TEST(IpNewtonStep, AverageComplementarityIsOverTheBounds) {
  const Point p;
  EXPECT_DOUBLE_EQ(AverageComplementarity(p.form, p.iterate), 2.325 / 4);
}

// z_L dw + (w - l) dz_L = mu - (w - l) z_L and -z_U dw + (u - w) dz_U = mu - (u - w) z_U,
// where a bound exists; dz of an entry without the bound is not touched.
TEST(IpNewtonStep, BoundMultiplierStepLinearizesTheComplementarity) {
  const Point p;
  const std::vector<double> dw = {0.4, -0.3, 0, 0.2};
  std::vector<double> dz_lower(4, 99), dz_upper(4, 99);
  BoundMultiplierStep(p.form, p.iterate, dw, kMu, &dz_lower, &dz_upper);
  for (int i = 0; i < 4; ++i) {
    if (p.form.HasLower(i)) {
      const double s = p.iterate.w[i] - p.form.lower[i];
      EXPECT_NEAR(p.iterate.z_lower[i] * dw[i] + s * dz_lower[i], kMu - s * p.iterate.z_lower[i],
                  1e-14)
          << "entry " << i;
    } else {
      EXPECT_EQ(dz_lower[i], 99) << "entry " << i;
    }
    if (p.form.HasUpper(i)) {
      const double s = p.form.upper[i] - p.iterate.w[i];
      EXPECT_NEAR(-p.iterate.z_upper[i] * dw[i] + s * dz_upper[i], kMu - s * p.iterate.z_upper[i],
                  1e-14)
          << "entry " << i;
    } else {
      EXPECT_EQ(dz_upper[i], 99) << "entry " << i;
    }
  }
}

// Eliminating dz from the Lagrangian's row (... - dz_L + dz_U) leaves Sigma dw on the
// diagonal: Sigma_i = d(dz_U_i - dz_L_i) / d(dw_i), here from two steps' dz.
TEST(IpNewtonStep, BoundTermsAreTheEliminatedMultiplierStepsSlope) {
  const Point p;
  std::vector<double> sigma(4, NAN);
  BoundTerms(p.form, p.iterate, &sigma);
  const std::vector<double> zero(4, 0.0), dw = {1, 1, 1, 1};
  std::vector<double> l0(4, 0), u0(4, 0), l1(4, 0), u1(4, 0);
  BoundMultiplierStep(p.form, p.iterate, zero, kMu, &l0, &u0);
  BoundMultiplierStep(p.form, p.iterate, dw, kMu, &l1, &u1);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(sigma[i], (u1[i] - u0[i]) - (l1[i] - l0[i]), 1e-14) << "entry " << i;
  EXPECT_EQ(sigma[2], 0);  // the fixed variable has no bound terms
  // x0: 0.3 / 1.25 + 0.6 / 1.75
  EXPECT_DOUBLE_EQ(sigma[0], 0.3 / 1.25 + 0.6 / 1.75);
}

}  // namespace
}  // namespace stsopt::ip_algorithm
