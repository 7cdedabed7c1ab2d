#include "transcription/term_assembly.h"

#include <algorithm>
#include <map>

namespace stsopt::transcription {

int TermAssembly::AddRow(double lower, double upper, double scale) {
  row_lower_.push_back(lower);
  row_upper_.push_back(upper);
  row_scales_.push_back(scale);
  return static_cast<int>(row_lower_.size()) - 1;
}

void TermAssembly::AddLinear(int row, const LinearCombination& combination, double scale) {
  for (const auto& [variable, weight] : combination) linear_.push_back({row, variable, scale * weight});
}

void TermAssembly::AddTerm(Term term) { terms_.push_back({std::move(term), {}, {}}); }

void TermAssembly::WiredTerm::Gather(const double* x, double* w) const {
  for (size_t a = 0; a < term.inputs.size(); ++a) {
    double sum = 0.0;
    for (const auto& [variable, weight] : term.inputs[a]) sum += weight * x[variable];
    w[a] = sum;
  }
}

void TermAssembly::Constraints(const double* x, double* g) const {
  std::fill(g, g + num_rows(), 0.0);
  for (const LinearEntry& e : linear_) g[e.row] += e.coefficient * x[e.variable];
  double w[32], out[32];
  for (const WiredTerm& wired : terms_) {
    const Term& term = wired.term;
    wired.Gather(x, w);
    term.function->Value(w, out);
    for (size_t o = 0; o < term.rows.size(); ++o)
      for (const auto& [row, scale] : term.rows[o]) g[row] += scale * out[o];
  }
}

void TermAssembly::JacobianValues(const double* x, double* values) const {
  std::fill(values, values + jacobian_pattern_.size(), 0.0);
  for (size_t e = 0; e < linear_.size(); ++e) values[linear_slots_[e]] += linear_[e].coefficient;
  double w[32], out[32], jacobian[32 * 32];
  for (const WiredTerm& wired : terms_) {
    wired.Gather(x, w);
    wired.term.function->Jacobian(w, out, jacobian);
    for (const Scatter& s : wired.jacobian_scatter) values[s.slot] += s.coefficient * jacobian[s.source];
  }
}

void TermAssembly::HessianValues(const double* x, const double* multipliers,
                                 double* values) const {
  std::fill(values, values + hessian_pattern_.size(), 0.0);
  double w[32], weights[32], hessian[32 * 32];
  for (const WiredTerm& wired : terms_) {
    const Term& term = wired.term;
    bool any = false;
    for (size_t o = 0; o < term.rows.size(); ++o) {
      weights[o] = 0.0;
      for (const auto& [row, scale] : term.rows[o]) weights[o] += scale * multipliers[row];
      any = any || weights[o] != 0.0;
    }
    if (!any) continue;
    wired.Gather(x, w);
    term.function->Hessian(w, weights, hessian);
    for (const Scatter& s : wired.hessian_scatter) values[s.slot] += s.coefficient * hessian[s.source];
  }
}

void TermAssembly::BuildSparsity() {
  std::map<std::pair<int, int>, int> jacobian_slots, hessian_slots;
  auto slot_of = [](std::map<std::pair<int, int>, int>& slots, nlp::SparsityPattern& pattern,
                    int row, int col) {
    auto [it, inserted] = slots.emplace(std::make_pair(row, col), pattern.size());
    if (inserted) {
      pattern.rows.push_back(row);
      pattern.cols.push_back(col);
    }
    return it->second;
  };
  linear_slots_.clear();
  for (const LinearEntry& e : linear_)
    linear_slots_.push_back(slot_of(jacobian_slots, jacobian_pattern_, e.row, e.variable));

  for (WiredTerm& wired : terms_) {
    const Term& term = wired.term;
    const int n = term.function->num_inputs();
    std::map<std::pair<int, int>, double> jacobian, hessian;  // (source, slot) -> coefficient
    for (const auto& [o, a] : term.function->jacobian_nonzeros())
      for (const auto& [row, scale] : term.rows[o])
        for (const auto& [variable, weight] : term.inputs[a])
          jacobian[{o * n + a, slot_of(jacobian_slots, jacobian_pattern_, row, variable)}] +=
              scale * weight;
    // The NLP Hessian block is A^T H A for the input map A; keep its lower triangle.
    for (const auto& [a, b] : term.function->hessian_nonzeros()) {
      for (const auto& [va, wa] : term.inputs[a]) {
        for (const auto& [vb, wb] : term.inputs[b]) {
          double coefficient = wa * wb;
          if (a == b) {
            if (va < vb) continue;  // (vb, va) is the same lower entry
          } else if (va == vb) {
            coefficient *= 2.0;  // H_ab and H_ba both land on the diagonal
          }
          const int row = std::max(va, vb), col = std::min(va, vb);
          hessian[{a * n + b, slot_of(hessian_slots, hessian_pattern_, row, col)}] += coefficient;
        }
      }
    }
    for (const auto& [key, coefficient] : jacobian)
      wired.jacobian_scatter.push_back({key.first, key.second, coefficient});
    for (const auto& [key, coefficient] : hessian)
      wired.hessian_scatter.push_back({key.first, key.second, coefficient});
  }
}

}  // namespace stsopt::transcription
