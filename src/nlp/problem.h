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

// The stage structure of an optimal-control NLP, for a KKT solve that works stage by stage
// (issue 10): stage k owns the variables [variable_begin[k], variable_begin[k + 1]) and the
// rows [row_begin[k], row_begin[k + 1]). A row of stage k involves only the variables of stages
// k and k + 1: those reaching into stage k + 1 are what couples the two. So every Jacobian
// nonzero of a stage-k row and every Hessian nonzero lies in stage k's own block or in the
// coupling block of k and k + 1. The problem declares it from how it lays out its variables,
// not from its sparsity; empty (num_stages() == 0) is "no structure".
struct StageStructure {
  std::vector<int> variable_begin;  // num_stages() + 1, from 0 to num_variables
  std::vector<int> row_begin;       // num_stages() + 1, from 0 to num_constraints
  int num_stages() const {
    return variable_begin.empty() ? 0 : static_cast<int>(variable_begin.size()) - 1;
  }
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

  // See StageStructure; a problem that does not declare one has none.
  virtual StageStructure Stages() const { return {}; }
};

}  // namespace stsopt::nlp
