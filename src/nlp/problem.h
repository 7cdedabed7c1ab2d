// Our own NLP interface: what a transcription provides and what a solver backend consumes.
//   min f(x)  subject to  g_l <= g(x) <= g_u,  x_l <= x <= x_u.
// Sparse matrices are triplets; the Hessian of the Lagrangian is given as its lower triangle.
#pragma once

#include <vector>

namespace stsopt::nlp {

struct SparsityPattern {
  std::vector<int> rows;
  std::vector<int> cols;
  int size() const { return static_cast<int>(rows.size()); }
};

class Problem {
 public:
  virtual ~Problem() = default;

  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual void VariableBounds(double* lower, double* upper) const = 0;
  virtual void ConstraintBounds(double* lower, double* upper) const = 0;
  virtual void InitialPoint(double* x) const = 0;

  virtual double Objective(const double* x) const = 0;
  virtual void ObjectiveGradient(const double* x, double* gradient) const = 0;
  virtual void Constraints(const double* x, double* g) const = 0;

  virtual const SparsityPattern& JacobianPattern() const = 0;
  virtual void JacobianValues(const double* x, double* values) const = 0;

  // Lower triangle of objective_factor * Hess f + sum_i multipliers[i] * Hess g_i.
  virtual const SparsityPattern& HessianPattern() const = 0;
  virtual void HessianValues(const double* x, double objective_factor, const double* multipliers,
                             double* values) const = 0;
};

}  // namespace stsopt::nlp
