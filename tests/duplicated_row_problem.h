// A small NLP whose KKT matrix is singular without delta_c, for the backends' regularization:
//   min x0^2 + x1^2 + x2^2  s.t.  x0 + x1 = 1,  2 x0 + 2 x1 = 2  (the rows are one),
// optimum x = (0.5, 0.5, 0), where only y0 + 2 y1 = -1 is determined. Two stages (x0, x1 with
// both rows; x2), for a stage-wise KKT solve; the backends' tests use it for ipopt-ldl too.
#pragma once

#include <cmath>

#include "nlp/problem.h"

namespace stsopt {

class DuplicatedRow : public nlp::Problem {
 public:
  DuplicatedRow() {
    jacobian_.rows = {0, 0, 1, 1};
    jacobian_.cols = {0, 1, 0, 1};
    hessian_.rows = {0, 1, 2};
    hessian_.cols = {0, 1, 2};
  }
  int num_variables() const override { return 3; }
  int num_constraints() const override { return 2; }
  void VariableBounds(double* lower, double* upper) const override {
    for (int i = 0; i < 3; ++i) lower[i] = -INFINITY, upper[i] = INFINITY;
  }
  void ConstraintBounds(double* lower, double* upper) const override {
    lower[0] = upper[0] = 1;
    lower[1] = upper[1] = 2;
  }
  void InitialPoint(double* x) const override { x[0] = 0.2, x[1] = 0.1, x[2] = 0.3; }
  double Objective(const double* x) const override {
    return x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
  }
  void ObjectiveGradient(const double* x, double* g) const override {
    for (int i = 0; i < 3; ++i) g[i] = 2 * x[i];
  }
  void Constraints(const double* x, double* g) const override {
    g[0] = x[0] + x[1];
    g[1] = 2 * x[0] + 2 * x[1];
  }
  const nlp::SparsityPattern& JacobianPattern() const override { return jacobian_; }
  void JacobianValues(const double*, double* v) const override { v[0] = v[1] = 1, v[2] = v[3] = 2; }
  const nlp::SparsityPattern& HessianPattern() const override { return hessian_; }
  void HessianValues(const double*, double factor, const double*, double* v) const override {
    v[0] = v[1] = v[2] = 2 * factor;
  }
  nlp::StageStructure Stages() const override { return {{0, 2, 3}, {0, 2, 2}}; }

 private:
  nlp::SparsityPattern jacobian_, hessian_;
};

}  // namespace stsopt
