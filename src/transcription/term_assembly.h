// The rows of an NLP as a sum of terms: linear entries, and point functions (point_function.h)
// whose inputs are linear combinations of the NLP's variables and whose outputs land, each
// times a scale, on rows. This file finds the sparsity of such a sum once and evaluates its
// values, Jacobian and the Hessian of its Lagrangian; the row families (row_family.h) only say
// which rows and terms there are.
#pragma once

#include <utility>
#include <vector>

#include "nlp/problem.h"
#include "transcription/point_function.h"

namespace stsopt::transcription {

using LinearCombination = std::vector<std::pair<int, double>>;  // (variable, weight)

// One point function, wired to the NLP's variables and rows.
struct Term {
  const PointFunction* function = nullptr;
  std::vector<LinearCombination> inputs;                   // per function input
  std::vector<std::vector<std::pair<int, double>>> rows;  // per output: (row, scale)
};

class TermAssembly {
 public:
  // A new row lower <= g <= upper whose typical size is `scale`; returns its index.
  int AddRow(double lower, double upper, double scale);
  // g[row] += scale * sum of weight * x[variable] over `combination`.
  void AddLinear(int row, const LinearCombination& combination, double scale);
  // The term's function must outlive this object.
  void AddTerm(Term term);

  int num_rows() const { return static_cast<int>(row_lower_.size()); }
  const std::vector<double>& row_lower() const { return row_lower_; }
  const std::vector<double>& row_upper() const { return row_upper_; }
  const std::vector<double>& row_scales() const { return row_scales_; }

  // Once, after the last row and term.
  void BuildSparsity();
  const nlp::SparsityPattern& jacobian_pattern() const { return jacobian_pattern_; }
  // Lower triangle.
  const nlp::SparsityPattern& hessian_pattern() const { return hessian_pattern_; }

  void Constraints(const double* x, double* g) const;
  void JacobianValues(const double* x, double* values) const;
  // Lower triangle of sum_i multipliers[i] * Hess g_i.
  void HessianValues(const double* x, const double* multipliers, double* values) const;

 private:
  struct Scatter {
    int source;  // index into the dense Jacobian / Hessian of the point function
    int slot;    // index into the NLP's values
    double coefficient;
  };
  struct WiredTerm {
    Term term;
    std::vector<Scatter> jacobian_scatter, hessian_scatter;
    void Gather(const double* x, double* w) const;
  };
  struct LinearEntry {
    int row, variable;
    double coefficient;
  };

  std::vector<double> row_lower_, row_upper_, row_scales_;
  std::vector<WiredTerm> terms_;
  std::vector<LinearEntry> linear_;
  nlp::SparsityPattern jacobian_pattern_, hessian_pattern_;
  std::vector<int> linear_slots_;  // Jacobian slot of each linear entry
};

}  // namespace stsopt::transcription
