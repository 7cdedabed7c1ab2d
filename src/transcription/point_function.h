// A small smooth map R^n -> R^m evaluated at one grid point, with exact first and second
// derivatives from Eigen's forward-mode AutoDiff. The transcription assembles the NLP from
// many such evaluations; this file is the only place that knows how derivatives are taken.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <memory>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

namespace stsopt::transcription {

class PointFunction {
 public:
  virtual ~PointFunction() = default;
  virtual int num_inputs() const = 0;
  virtual int num_outputs() const = 0;
  virtual void Value(const double* input, double* output) const = 0;
  // jacobian: row-major num_outputs x num_inputs.
  virtual void Jacobian(const double* input, double* output, double* jacobian) const = 0;
  // hessian: row-major num_inputs x num_inputs of sum_i weights[i] * output_i. Only the
  // lower-triangle entries in hessian_nonzeros() are written; the caller mirrors them.
  virtual void Hessian(const double* input, const double* weights, double* hessian) const = 0;

  // Structural non-zeros, found once by probing (see ProbeSparsity).
  const std::vector<std::pair<int, int>>& jacobian_nonzeros() const { return jacobian_nonzeros_; }
  // Lower triangle (first >= second).
  const std::vector<std::pair<int, int>>& hessian_nonzeros() const { return hessian_nonzeros_; }

 protected:
  std::vector<std::pair<int, int>> jacobian_nonzeros_;
  std::vector<std::pair<int, int>> hessian_nonzeros_;
};

// Functor: static constexpr int kInputs, kOutputs;
//          template <class T> void operator()(const T* input, T* output) const;
// and optionally its own exact second derivatives, used instead of nested AutoDiff:
//          void Hessian(const double* input, const double* weights, double* lower) const;
// which writes d2 (sum_o weights[o] output_o) / d input_i d input_j into lower[i * kInputs + j]
// for i >= j (entries it leaves alone must be zero). The sparsity is still probed by AutoDiff.
template <class Functor, class = void>
struct HasOwnHessian : std::false_type {};
template <class Functor>
struct HasOwnHessian<Functor, std::void_t<decltype(std::declval<const Functor&>().Hessian(
                                  std::declval<const double*>(), std::declval<const double*>(),
                                  std::declval<double*>()))>> : std::true_type {};

template <class Functor>
class AutoDiffPointFunction final : public PointFunction {
  static constexpr int kIn = Functor::kInputs;
  static constexpr int kOut = Functor::kOutputs;
  using FirstOrder = Eigen::AutoDiffScalar<Eigen::Matrix<double, kIn, 1>>;
  // Second order: the derivative vectors are sized to the curved inputs only.
  using InnerVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kIn, 1>;
  using Inner = Eigen::AutoDiffScalar<InnerVector>;
  using OuterVector = Eigen::Matrix<Inner, Eigen::Dynamic, 1, 0, kIn, 1>;
  using SecondOrder = Eigen::AutoDiffScalar<OuterVector>;

 public:
  explicit AutoDiffPointFunction(Functor functor) : functor_(std::move(functor)) {
    ProbeSparsity();
  }

  int num_inputs() const override { return kIn; }
  int num_outputs() const override { return kOut; }

  void Value(const double* input, double* output) const override { functor_(input, output); }

  void Jacobian(const double* input, double* output, double* jacobian) const override {
    FirstOrder in[kIn], out[kOut];
    for (int i = 0; i < kIn; ++i) in[i] = FirstOrder(input[i], kIn, i);
    functor_(in, out);
    for (int o = 0; o < kOut; ++o) {
      output[o] = out[o].value();
      const int n = static_cast<int>(out[o].derivatives().size());
      for (int i = 0; i < kIn; ++i) jacobian[o * kIn + i] = i < n ? out[o].derivatives()(i) : 0.0;
    }
  }

  void Hessian(const double* input, const double* weights, double* hessian) const override {
    if (curved_inputs_.empty()) return;
    if constexpr (HasOwnHessian<Functor>::value) {
      double lower[kIn * kIn] = {};
      functor_.Hessian(input, weights, lower);
      for (const auto& [row, col] : hessian_nonzeros_) hessian[row * kIn + col] = lower[row * kIn + col];
    } else {
      AutoDiffHessian(input, weights, hessian);
    }
  }

  // The nested-AutoDiff Hessian, whether or not the functor has its own (tests compare them).
  void AutoDiffHessian(const double* input, const double* weights, double* hessian) const {
    if (curved_inputs_.empty()) return;
    double dense[kIn * kIn];
    SeededHessian(input, weights, curved_inputs_, dense);
    const int seeds = static_cast<int>(curved_inputs_.size());
    for (const auto& [row, col] : hessian_nonzeros_)
      hessian[row * kIn + col] = dense[seed_of_[row] * seeds + seed_of_[col]];
  }

 private:
  // Hessian of sum_o weights[o] * output_o with respect to the inputs in `seeds`:
  // dense[a * seeds.size() + b] = d2 / d seeds[a] d seeds[b].
  void SeededHessian(const double* input, const double* weights, const std::vector<int>& seeds,
                     double* dense) const {
    const int n = static_cast<int>(seeds.size());
    SecondOrder in[kIn], out[kOut];
    for (int i = 0; i < kIn; ++i) {
      in[i].value() = Inner(input[i], InnerVector::Zero(n));
      in[i].derivatives() = OuterVector::Constant(n, Inner(0.0, InnerVector::Zero(n)));
    }
    for (int a = 0; a < n; ++a) {
      in[seeds[a]].value().derivatives()(a) = 1.0;
      in[seeds[a]].derivatives()(a).value() = 1.0;
    }
    functor_(in, out);
    SecondOrder lagrangian = out[0] * weights[0];
    for (int o = 1; o < kOut; ++o) lagrangian += out[o] * weights[o];
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        // Outputs that do not depend on the seeds come back with empty derivative vectors.
        double value = 0.0;
        if (lagrangian.derivatives().size() > a) {
          const Inner& d = lagrangian.derivatives()(a);
          if (d.derivatives().size() > b) value = d.derivatives()(b);
        }
        dense[a * n + b] = value;
      }
    }
  }

  // Entries that vanish at two random points are structurally zero with probability one:
  // forward AD propagates exact zeros for inputs that do not enter.
  void ProbeSparsity() {
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> draw(0.3, 1.7);
    std::vector<int> all(kIn);
    for (int i = 0; i < kIn; ++i) all[i] = i;
    bool jac_seen[kOut * kIn] = {};
    bool hess_seen[kIn * kIn] = {};
    for (int probe = 0; probe < 2; ++probe) {
      double input[kIn], output[kOut], weights[kOut], jacobian[kOut * kIn], hessian[kIn * kIn];
      for (double& v : input) v = draw(random);
      for (double& v : weights) v = draw(random);
      Jacobian(input, output, jacobian);
      SeededHessian(input, weights, all, hessian);
      for (int k = 0; k < kOut * kIn; ++k) jac_seen[k] = jac_seen[k] || jacobian[k] != 0.0;
      for (int k = 0; k < kIn * kIn; ++k) hess_seen[k] = hess_seen[k] || hessian[k] != 0.0;
    }
    for (int o = 0; o < kOut; ++o)
      for (int i = 0; i < kIn; ++i)
        if (jac_seen[o * kIn + i]) jacobian_nonzeros_.emplace_back(o, i);
    for (int i = 0; i < kIn; ++i) {
      bool curved = false;
      for (int j = 0; j < kIn; ++j) curved = curved || hess_seen[i * kIn + j];
      seed_of_[i] = curved ? static_cast<int>(curved_inputs_.size()) : -1;
      if (curved) curved_inputs_.push_back(i);
      for (int j = 0; j <= i; ++j)
        if (hess_seen[i * kIn + j] || hess_seen[j * kIn + i]) hessian_nonzeros_.emplace_back(i, j);
    }
  }

  Functor functor_;
  std::vector<int> curved_inputs_;  // inputs with any second derivative: the Hessian's seeds
  int seed_of_[kIn] = {};
};

template <class Functor>
std::unique_ptr<PointFunction> MakePointFunction(Functor functor) {
  return std::make_unique<AutoDiffPointFunction<Functor>>(std::move(functor));
}

}  // namespace stsopt::transcription
