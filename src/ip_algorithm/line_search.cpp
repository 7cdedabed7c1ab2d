#include "ip_algorithm/line_search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ip_algorithm/ip_iterate.h"

namespace stsopt::ip_algorithm {
namespace {

// Waechter & Biegler 2006, section 3.11 (IPOPT's defaults).
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kDelta = 1, kSTheta = 1.1, kSPhi = 2.3;
constexpr double kEta = 1e-4, kGammaAlpha = 0.05;
constexpr double kSmallestAlpha = 1e-16;
constexpr int kMaxCorrections = 4;
constexpr double kCorrectionProgress = 0.99;  // kappa_soc

enum class Verdict { kRejected, kFType, kHType };

// The acceptance test of a trial at step `alpha`.
Verdict Judge(const LineSearchInput& input, const Filter& filter, double alpha,
              const LineSearchPoint& point) {
  const double theta = input.current.theta, phi = input.current.phi;
  const double gd = input.directional_derivative;
  if (point.theta > input.theta_max || !filter.Acceptable(point.theta, point.phi))
    return Verdict::kRejected;
  const bool switching =
      gd < 0 && alpha * std::pow(-gd, kSPhi) > kDelta * std::pow(theta, kSTheta);
  if (switching && theta <= input.theta_min)
    return point.phi <= phi + kEta * alpha * gd ? Verdict::kFType : Verdict::kRejected;
  if (point.theta <= (1 - kGammaTheta) * theta || point.phi <= phi - kGammaPhi * theta)
    return Verdict::kHType;
  return Verdict::kRejected;
}

}  // namespace

LineSearchOutcome FilterLineSearch(
    const LineSearchInput& input, Filter* filter,
    const std::function<bool(double alpha, LineSearchPoint* point)>& trial,
    const std::function<bool(int k, LineSearchPoint* point)>& correction) {
  const double theta = input.current.theta, phi = input.current.phi;
  const double gd = input.directional_derivative;
  double alpha_min = kGammaTheta;
  if (gd < 0) {
    alpha_min = std::min(kGammaTheta, kGammaPhi * theta / -gd);
    if (theta <= input.theta_min)
      alpha_min = std::min(alpha_min, kDelta * std::pow(theta, kSTheta) / std::pow(-gd, kSPhi));
  }
  alpha_min = std::max(kGammaAlpha * alpha_min, kSmallestAlpha);

  LineSearchOutcome outcome;
  const auto accept = [&](Verdict verdict, double alpha) {
    outcome.accepted = true;
    outcome.alpha = alpha;
    if (verdict == Verdict::kHType) {
      filter->Add((1 - kGammaTheta) * theta, phi - kGammaPhi * theta);
      outcome.filter_augmented = true;
    }
    return outcome;
  };
  for (double alpha = input.alpha_max; alpha >= alpha_min; alpha *= 0.5) {
    ++outcome.trials;
    LineSearchPoint point;
    if (!trial(alpha, &point)) continue;
    const Verdict verdict = Judge(input, *filter, alpha, point);
    if (verdict != Verdict::kRejected) return accept(verdict, alpha);
    if (alpha != input.alpha_max || !correction || point.theta < theta) continue;
    // Second-order corrections of the full step, while they keep reducing theta.
    double previous_theta = point.theta;
    for (int k = 1; k <= kMaxCorrections; ++k) {
      LineSearchPoint corrected;
      if (!correction(k, &corrected)) break;
      const Verdict corrected_verdict = Judge(input, *filter, alpha, corrected);
      if (corrected_verdict != Verdict::kRejected) {
        outcome.correction = k;
        return accept(corrected_verdict, alpha);
      }
      if (corrected.theta > kCorrectionProgress * previous_theta) break;
      previous_theta = corrected.theta;
    }
  }
  return outcome;
}

LineSearchOutcome SearchAlongStep(const LineSearchInput& input, const SearchDirection& direction,
                                  const SlackForm& form, bool print_trials, Filter* filter,
                                  TrialPoints* points, std::vector<double>* w_trial) {
  const std::vector<double>& w = *direction.w;
  std::vector<double>& dw = *direction.dw;
  const int size = form.size();
  double step_size = 0;
  for (int i = 0; i < size; ++i)
    step_size = std::max(step_size, std::abs(dw[i]) / (1 + std::abs(w[i])));
  if (step_size < 10 * std::numeric_limits<double>::epsilon()) {
    LineSearchOutcome outcome;
    outcome.tiny = true;
    outcome.alpha = input.alpha_max;
    for (int i = 0; i < size; ++i) (*w_trial)[i] = w[i] + outcome.alpha * dw[i];
    LineSearchPoint point;
    outcome.accepted = points->EvaluateTrial(*w_trial, &point);
    return outcome;
  }
  const int m = static_cast<int>(direction.c->size());
  std::vector<double> c_correction, dw_correction, dy_correction;
  double alpha_correction = 0;
  LineSearchOutcome searched = FilterLineSearch(
      input, filter,
      [&](double a, LineSearchPoint* point) {
        for (int i = 0; i < size; ++i) (*w_trial)[i] = w[i] + a * dw[i];
        if (!points->EvaluateTrial(*w_trial, point)) return false;
        if (print_trials)
          std::fprintf(stderr,
                       "     trial %.3e: theta %.6e phi %.10e (theta %.6e phi %.10e gd %.3e)\n", a,
                       point->theta, point->phi, input.current.theta, input.current.phi,
                       input.directional_derivative);
        return true;
      },
      [&](int k, LineSearchPoint* point) {
        // c_soc = alpha c(w) + c(w_trial), then alpha_soc c_soc + c(w_soc): the step for
        // the constraints' second-order term (Waechter & Biegler 2006, A-5.5 to ).
        if (k == 1) c_correction.resize(m), dw_correction.resize(size), dy_correction.resize(m);
        const double weight = k == 1 ? input.alpha_max : alpha_correction;
        const std::vector<double>& base = k == 1 ? *direction.c : c_correction;
        const std::vector<double>& trial_c = points->LastConstraints();
        for (int j = 0; j < m; ++j) c_correction[j] = weight * base[j] + trial_c[j];
        points->SolveForConstraints(c_correction, &dw_correction, &dy_correction);
        alpha_correction = PrimalStepToBoundary(form, w, dw_correction, direction.tau);
        for (int i = 0; i < size; ++i) (*w_trial)[i] = w[i] + alpha_correction * dw_correction[i];
        return points->EvaluateTrial(*w_trial, point);
      });
  if (searched.correction > 0) {
    dw.swap(dw_correction);
    direction.dy->swap(dy_correction);
    searched.alpha = alpha_correction;
  }
  return searched;
}

}  // namespace stsopt::ip_algorithm
