// The trial loop of stage-ipm's line search (ip_algorithm/line_search.h) on a problem small
// enough to follow by hand: w = (w0, w1), one equality row c(w) = w1 - w0^2, phi(w) = -w0,
// the Newton system [I J^T; J 0] with J = (-2 w0, 1) at the current point and r_w = grad phi.
// Every expected number below is worked out in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ip_algorithm/filter.h"
#include "ip_algorithm/line_search.h"
#include "ip_algorithm/slack_form.h"

namespace stsopt::ip_algorithm {
namespace {

class Parabola : public TrialPoints {
 public:
  explicit Parabola(std::vector<double> w) : w_(std::move(w)) {}
  double C(const std::vector<double>& w) const { return w[1] - w[0] * w[0]; }
  bool EvaluateTrial(const std::vector<double>& w, LineSearchPoint* point) override {
    ++evaluations;
    if (w[0] > domain_end) return false;
    last_c_ = {C(w)};
    *point = {std::abs(last_c_[0]), -w[0]};
    return true;
  }
  const std::vector<double>& LastConstraints() const override { return last_c_; }
  // [I J^T; J 0] [dw; dy] = -[r_w; c], r_w = (-1, 0): dw = -r_w - J^T dy, and J dw = -c gives
  // dy = (J (-r_w) + c) / (J J^T).
  void SolveForConstraints(const std::vector<double>& c, std::vector<double>* dw,
                           std::vector<double>* dy) override {
    corrected_c.push_back(c[0]);
    const double j0 = -2 * w_[0], j1 = 1;
    const double y = (j0 * 1 + c[0]) / (j0 * j0 + j1 * j1);
    *dy = {y};
    *dw = {1 - j0 * y, -j1 * y};
  }
  double domain_end = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  std::vector<double> corrected_c;

 private:
  std::vector<double> w_, last_c_;
};

SlackForm TwoFreeVariables() {
  SlackForm form;
  form.num_variables = 2;
  form.num_rows = 1;
  form.slack_of_row = {-1};
  form.fixed = {0, 0};
  form.lower = {-INFINITY, -INFINITY};
  form.upper = {INFINITY, INFINITY};
  return form;
}

struct Case {
  std::vector<double> w, c, dw, dy, w_trial{0, 0};
  LineSearchInput input;
};

// From w: the Newton step (Parabola::SolveForConstraints with c(w)) and the filter's input.
Case From(std::vector<double> w, double theta_max) {
  Case k;
  k.w = w;
  k.c = {w[1] - w[0] * w[0]};
  Parabola(w).SolveForConstraints(k.c, &k.dw, &k.dy);
  k.input.current = {std::abs(k.c[0]), -w[0]};
  k.input.directional_derivative = -k.dw[0];  // grad phi = (-1, 0)
  k.input.alpha_max = 1;
  k.input.theta_max = theta_max;
  k.input.theta_min = 1e-4;
  return k;
}

LineSearchOutcome Search(Case* k, const SlackForm& form, Filter* filter, Parabola* points) {
  const SearchDirection direction{&k->w, &k->c, &k->dw, &k->dy, 0.99};
  return SearchAlongStep(k->input, direction, form, false, filter, points, &k->w_trial);
}

void ExpectAccepted(const LineSearchOutcome& outcome, double alpha, int correction,
                    bool filter_augmented) {
  EXPECT_TRUE(outcome.accepted);
  EXPECT_DOUBLE_EQ(outcome.alpha, alpha);
  EXPECT_EQ(outcome.correction, correction);
  EXPECT_EQ(outcome.filter_augmented, filter_augmented);
}

// From (0, 0.5): dw = (1, -0.5), the full step to (1, 0) has theta 1 > 0.5 but phi -1 below
// 0 - 1e-8 theta: an h-type step, and the filter gains (0.5 (1 - 1e-5), -0.5e-8).
TEST(LineSearch, TakesAnHTypeFullStepAndAugmentsTheFilter) {
  Case k = From({0, 0.5}, 1e4);
  ASSERT_DOUBLE_EQ(k.dw[0], 1);
  ASSERT_DOUBLE_EQ(k.dw[1], -0.5);
  Filter filter;
  Parabola points(k.w);
  const LineSearchOutcome outcome = Search(&k, TwoFreeVariables(), &filter, &points);
  ExpectAccepted(outcome, 1, 0, true);
  EXPECT_EQ(outcome.trials, 1);
  EXPECT_EQ(k.w_trial, (std::vector<double>{1, 0}));
  EXPECT_EQ(filter.size(), 1);
  EXPECT_FALSE(filter.Acceptable(0.5 * (1 - 1e-5), -0.5e-8));
  EXPECT_TRUE(filter.Acceptable(0.5 * (1 - 1e-5) - 1e-9, 0));
  EXPECT_TRUE(filter.Acceptable(1, -0.5e-8 - 1e-9));
}

// The full step's point (1, 0) is outside the functions' domain (w0 <= 0.75): no correction
// of a point that has none, alpha halves to (0.5, 0.25) on the parabola, theta 0.
TEST(LineSearch, HalvesAStepThatLeavesTheDomain) {
  Case k = From({0, 0.5}, 1e4);
  Filter filter;
  Parabola points(k.w);
  points.domain_end = 0.75;
  const LineSearchOutcome outcome = Search(&k, TwoFreeVariables(), &filter, &points);
  ExpectAccepted(outcome, 0.5, 0, true);
  EXPECT_EQ(outcome.trials, 2);
  EXPECT_TRUE(points.corrected_c.empty());
  EXPECT_EQ(k.w_trial, (std::vector<double>{0.5, 0.25}));
}

// From (0, 0) with theta_max 0.5: the full step (1, 0) has theta 1 > theta_max. The
// correction's residual is c_soc = 1 c(w) + c(1, 0) = -1, its step dw = (1, 1), dy = -1 to
// (1, 1) on the parabola: theta 0, an f-type step (theta 0 <= theta_min, Armijo
// -1 <= 0 - 1e-4), taken with the correction's direction and no filter entry.
TEST(LineSearch, TakesASecondOrderCorrectionOfARejectedFullStep) {
  Case k = From({0, 0}, 0.5);
  Filter filter;
  Parabola points(k.w);
  const LineSearchOutcome outcome = Search(&k, TwoFreeVariables(), &filter, &points);
  ExpectAccepted(outcome, 1, 1, false);
  EXPECT_EQ(points.corrected_c, (std::vector<double>{-1}));
  EXPECT_EQ(k.dw, (std::vector<double>{1, 1}));
  EXPECT_EQ(k.dy, (std::vector<double>{-1}));
  EXPECT_EQ(k.w_trial, (std::vector<double>{1, 1}));
}

// The same with w1 <= 0.5: the correction's step (1, 1) is cut by the fraction to the
// boundary, alpha_soc = 0.99 (0.5 - 0) / 1 = 0.495, to (0.495, 0.495): theta
// 0.495 - 0.495^2 = 0.249975 <= 0.5, Armijo at the full step's alpha 1 holds (-0.495 <=
// -1e-4), accepted with alpha 0.495.
TEST(LineSearch, CutsASecondOrderCorrectionAtTheBoundary) {
  Case k = From({0, 0}, 0.5);
  SlackForm form = TwoFreeVariables();
  form.upper[1] = 0.5;
  Filter filter;
  Parabola points(k.w);
  const LineSearchOutcome outcome = Search(&k, form, &filter, &points);
  ExpectAccepted(outcome, 0.495, 1, false);
  EXPECT_DOUBLE_EQ(k.w_trial[0], 0.495);
  EXPECT_DOUBLE_EQ(k.w_trial[1], 0.495);
}

// From (0, 0.5) with a filter entry (0.8, -2) that dominates the full step's (1, -1): the
// correction c_soc = 0.5 + (-1) = -0.5, dw = (1, 0.5) to (1, 1), theta 0 and phi -1, which the
// entry does not dominate; theta 0.5 > theta_min, so an h-type step (0 <= (1 - 1e-5) 0.5).
TEST(LineSearch, CorrectsAFullStepTheFilterRejects) {
  Case k = From({0, 0.5}, 1e4);
  Filter filter;
  filter.Add(0.8, -2);
  Parabola points(k.w);
  const LineSearchOutcome outcome = Search(&k, TwoFreeVariables(), &filter, &points);
  ExpectAccepted(outcome, 1, 1, true);
  EXPECT_EQ(points.corrected_c, (std::vector<double>{-0.5}));
  EXPECT_EQ(k.w_trial, (std::vector<double>{1, 1}));
  EXPECT_EQ(filter.size(), 2);
}

// A step below 10 eps (1 + |w|) everywhere is taken whole, with no filter test (the filter
// here would reject everything).
TEST(LineSearch, TakesATinyStepWhole) {
  Case k = From({0, 0}, 1e4);
  k.dw = {1e-16, -1e-16};
  k.input.alpha_max = 0.75;
  Filter filter;
  filter.Add(0, -1e300);
  Parabola points(k.w);
  const LineSearchOutcome outcome = Search(&k, TwoFreeVariables(), &filter, &points);
  EXPECT_TRUE(outcome.tiny);
  EXPECT_TRUE(outcome.accepted);
  EXPECT_EQ(outcome.alpha, 0.75);
  EXPECT_EQ(points.evaluations, 1);
  EXPECT_EQ(k.w_trial, (std::vector<double>{0.75 * 1e-16, 0.75 * -1e-16}));
  // Outside the domain it is not accepted.
  Parabola outside(k.w);
  outside.domain_end = -1;
  EXPECT_FALSE(Search(&k, TwoFreeVariables(), &filter, &outside).accepted);
}

}  // namespace
}  // namespace stsopt::ip_algorithm
