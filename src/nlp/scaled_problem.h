// Diagonal scaling of an NLP: the solver sees x~ = x / d, g~ = g / c, f~ = f / f0, so that a
// crane of 40 t and 50 m looks to it like one of 1 kg and 1 m. The transcription chooses the
// scales (it knows what every variable and row measures); this file only applies them, and
// maps primal and dual points between the two spaces. Every file stays in SI.
#pragma once

#include <string>
#include <vector>

#include "nlp/problem.h"
#include "stsopt/solve.h"

namespace stsopt::nlp {

struct Scaling {
  std::vector<double> variables;    // d_i > 0: the size of a typical x_i, in its own unit
  std::vector<double> constraints;  // c_j > 0: the size of a typical g_j
  double objective = 1.0;           // f0 > 0

  // Sizes match `problem` and every scale is finite and positive; else names the first bad one.
  bool FitsProblem(const Problem& problem, std::string* error) const;
};

class ScaledProblem final : public Problem {
 public:
  // `problem` and `scaling` must outlive this object; `scaling` must fit `problem`.
  ScaledProblem(const Problem& problem, const Scaling& scaling);

  int num_variables() const override { return problem_.num_variables(); }
  int num_constraints() const override { return problem_.num_constraints(); }
  void VariableBounds(double* lower, double* upper) const override;
  void ConstraintBounds(double* lower, double* upper) const override;
  void InitialPoint(double* x) const override;
  double Objective(const double* x) const override;
  void ObjectiveGradient(const double* x, double* gradient) const override;
  void Constraints(const double* x, double* g) const override;
  const SparsityPattern& JacobianPattern() const override { return problem_.JacobianPattern(); }
  void JacobianValues(const double* x, double* values) const override;
  const SparsityPattern& HessianPattern() const override { return problem_.HessianPattern(); }
  void HessianValues(const double* x, double objective_factor, const double* multipliers,
                     double* values) const override;
  // Diagonal scaling keeps every variable and row where it was.
  StageStructure Stages() const override { return problem_.Stages(); }

  // Primal and dual points between the spaces. With the Lagrangian f + lambda^T g - z_L^T x +
  // z_U^T x, lambda_j = f0 lambda~_j / c_j and z_i = f0 z~_i / d_i. Empty arrays stay empty.
  NlpIterate ToScaled(const NlpIterate& unscaled) const;
  NlpIterate FromScaled(const NlpIterate& scaled) const;

 private:
  void Unscale(const double* scaled_x, std::vector<double>* x) const;

  const Problem& problem_;
  const Scaling& scaling_;
  std::vector<double> jacobian_factor_, hessian_factor_;  // per nonzero
  mutable std::vector<double> x_, multipliers_;           // scratch, in the problem's units
};

}  // namespace stsopt::nlp
