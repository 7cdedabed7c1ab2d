#include "ip_algorithm/ip_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "ip_algorithm/augmented_system.h"
#include "ip_algorithm/barrier_update.h"
#include "ip_algorithm/filter.h"
#include "ip_algorithm/inertia_correction.h"
#include "ip_algorithm/ip_iterate.h"
#include "ip_algorithm/line_search.h"
#include "ip_algorithm/optimality_error.h"
#include "ip_algorithm/slack_form.h"
#include "nlp/warm_start.h"
#include "util/format.h"

namespace stsopt::ip_algorithm {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kBoundMultiplierSafeguard = 1e10;  // kappa_Sigma
constexpr double kLargestStartMultiplier = 1e3;     // IPOPT's constr_mult_init_max
constexpr double kMonotoneStartFactor = 0.8;  // IPOPT's adaptive_mu_monotone_init_factor
constexpr size_t kProgressReferences = 4;  // IPOPT's adaptive_mu_kkterror_red_iters
constexpr double kProgressFactor = 0.9999;   // adaptive_mu_kkterror_red_fact
constexpr double kLargestBarrierFactor = 1e3;  // IPOPT's mu_max_fact
constexpr double kDualToleranceUnscaled = 1, kPrimalToleranceUnscaled = 1e-4;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Adds the time of its scope to `*total`.
class ScopedTimer {
 public:
  explicit ScopedTimer(double* total) : total_(total), start_(Clock::now()) {}
  ~ScopedTimer() { *total_ += Seconds(start_); }

 private:
  double* total_;
  Clock::time_point start_;
};

// The problem's functions at one x, and what the method derives from them at one w.
struct PointValues {
  double objective = 0;
  std::vector<double> g, c;  // per row: g(x), and c(w) (g - g_l, or g - s)
  double theta = 0;          // ||c||_1
  std::vector<double> gradient, jacobian;  // of f, and of g in the problem's pattern
};

class Run {
 public:
  Run(const nlp::Problem& problem, const IpSettings& settings)
      : problem_(problem), settings_(settings) {}

  IpResult Solve(const NlpIterate* warm_start);

 private:
  bool Initialize(const NlpIterate* warm_start);
  // f, g and their derivatives at w's x, and c, theta; false when any is not finite (then the
  // line search treats the point as it treats one outside the functions' domain).
  bool Evaluate(const std::vector<double>& w, PointValues* values);
  void EstimateMultipliers();
  void LagrangianGradient(std::vector<double>* gradient) const;  // per entry of w
  void BarrierGradient(std::vector<double>* gradient) const;     // grad phi_mu, per entry of w
  double Barrier(const std::vector<double>& w, double objective) const;
  // Into the bounds of entry i of w, by `push` of max(1, |bound|) and at most `fraction` of
  // the bounds' range.
  void Push(int i, double push, double fraction, double* value) const;
  void SafeguardBoundMultipliers();
  void MoveBoundsOffTinySlacks();
  bool Finish(IpResult* result, SolveStatus status, const char* name, std::string message);

  const nlp::Problem& problem_;
  const IpSettings& settings_;
  SlackForm form_;
  AugmentedSystem system_;
  InertiaCorrection inertia_;
  Filter filter_;
  IpIterate iterate_;
  PointValues current_, trial_;
  std::vector<double> hessian_;
  double mu_ = 0;
  double evaluation_time_ = 0, kkt_time_ = 0;
  int factorizations_ = 0;
};

bool Run::Evaluate(const std::vector<double>& w, PointValues* values) {
  const int n = form_.num_variables, m = form_.num_rows;
  {
    const ScopedTimer timer(&evaluation_time_);
    values->objective = problem_.Objective(w.data());
    values->g.resize(m);
    problem_.Constraints(w.data(), values->g.data());
  }
  if (!std::isfinite(values->objective)) return false;
  values->c.resize(m);
  values->theta = 0;
  for (int j = 0; j < m; ++j) {
    if (!std::isfinite(values->g[j])) return false;
    const int slack = form_.slack_of_row[j];
    values->c[j] = values->g[j] - (slack >= 0 ? w[n + slack] : form_.equality_value[j]);
    values->theta += std::abs(values->c[j]);
  }
  values->gradient.resize(n);
  values->jacobian.resize(problem_.JacobianPattern().size());
  {
    const ScopedTimer timer(&evaluation_time_);
    problem_.ObjectiveGradient(w.data(), values->gradient.data());
    problem_.JacobianValues(w.data(), values->jacobian.data());
  }
  for (double v : values->gradient)
    if (!std::isfinite(v)) return false;
  for (double v : values->jacobian)
    if (!std::isfinite(v)) return false;
  return true;
}

void Run::LagrangianGradient(std::vector<double>* gradient) const {
  const int n = form_.num_variables;
  const nlp::SparsityPattern& pattern = problem_.JacobianPattern();
  std::vector<double>& out = *gradient;
  out.assign(form_.size(), 0.0);
  for (int i = 0; i < n; ++i) out[i] = current_.gradient[i];
  for (int k = 0; k < pattern.size(); ++k)
    out[pattern.cols[k]] += current_.jacobian[k] * iterate_.y[pattern.rows[k]];
  for (int s = 0; s < form_.num_slacks(); ++s) out[n + s] = -iterate_.y[form_.row_of_slack[s]];
  for (int i = 0; i < form_.size(); ++i) {
    if (i < n && form_.fixed[i]) {
      out[i] = 0;
      continue;
    }
    out[i] += -iterate_.z_lower[i] + iterate_.z_upper[i];
  }
}

void Run::BarrierGradient(std::vector<double>* gradient) const {
  const int n = form_.num_variables;
  std::vector<double>& out = *gradient;
  out.assign(form_.size(), 0.0);
  for (int i = 0; i < form_.size(); ++i) {
    if (i < n && form_.fixed[i]) continue;
    if (i < n) out[i] = current_.gradient[i];
    if (form_.HasLower(i)) out[i] -= mu_ / (iterate_.w[i] - form_.lower[i]);
    if (form_.HasUpper(i)) out[i] += mu_ / (form_.upper[i] - iterate_.w[i]);
  }
}

double Run::Barrier(const std::vector<double>& w, double objective) const {
  double sum = 0;
  for (int i = 0; i < form_.size(); ++i) {
    if (form_.HasLower(i)) sum += std::log(w[i] - form_.lower[i]);
    if (form_.HasUpper(i)) sum += std::log(form_.upper[i] - w[i]);
  }
  return objective - mu_ * sum;
}

void Run::Push(int i, double push, double fraction, double* value) const {
  const double l = form_.lower[i], u = form_.upper[i];
  const double range = u - l;
  if (form_.HasLower(i)) {
    double distance = push * std::max(1.0, std::abs(l));
    if (form_.HasUpper(i)) distance = std::min(distance, fraction * range);
    *value = std::max(*value, l + distance);
  }
  if (form_.HasUpper(i)) {
    double distance = push * std::max(1.0, std::abs(u));
    if (form_.HasLower(i)) distance = std::min(distance, fraction * range);
    *value = std::min(*value, u - distance);
  }
}

void Run::SafeguardBoundMultipliers() {
  // Waechter & Biegler 2006, eq. (16): keeps the primal-dual Sigma near the primal mu / s^2.
  for (int i = 0; i < form_.size(); ++i) {
    if (form_.HasLower(i)) {
      const double slack = iterate_.w[i] - form_.lower[i];
      iterate_.z_lower[i] = std::max(std::min(iterate_.z_lower[i], kBoundMultiplierSafeguard * mu_ / slack),
                                     mu_ / (kBoundMultiplierSafeguard * slack));
    }
    if (form_.HasUpper(i)) {
      const double slack = form_.upper[i] - iterate_.w[i];
      iterate_.z_upper[i] = std::max(std::min(iterate_.z_upper[i], kBoundMultiplierSafeguard * mu_ / slack),
                                     mu_ / (kBoundMultiplierSafeguard * slack));
    }
  }
}

void Run::MoveBoundsOffTinySlacks() {
  // A distance to a bound below the bound's rounding (late iterations with a large z, where
  // w - l ~ mu / z) would round to 0 and make mu / slack infinite: the bound moves out by
  // eps^(3/4) of its size, as IPOPT's slack_move does.
  const double epsilon = std::numeric_limits<double>::epsilon();
  const double move = std::pow(epsilon, 0.75);
  for (int i = 0; i < form_.size(); ++i) {
    if (form_.HasLower(i)) {
      const double size = std::max(1.0, std::abs(form_.lower[i]));
      if (iterate_.w[i] - form_.lower[i] < epsilon * size) form_.lower[i] -= move * size;
    }
    if (form_.HasUpper(i)) {
      const double size = std::max(1.0, std::abs(form_.upper[i]));
      if (form_.upper[i] - iterate_.w[i] < epsilon * size) form_.upper[i] += move * size;
    }
  }
}

void Run::EstimateMultipliers() {
  // Least squares (IPOPT's constraint multiplier initialization): [I J^T; J 0] [w; y] =
  // -[grad f - z; 0], as the augmented system with no Hessian, Sigma = 1 and no delta.
  const int size = form_.size(), m = form_.num_rows;
  std::vector<double> zero_hessian(hessian_.size(), 0.0), ones(size, 1.0);
  iterate_.y.assign(m, 0.0);
  std::vector<double> r(size, 0.0), zero_rows(m, 0.0), dw(size), y(m);
  for (int i = 0; i < form_.num_variables; ++i) r[i] = current_.gradient[i];
  for (int i = 0; i < size; ++i) r[i] += -iterate_.z_lower[i] + iterate_.z_upper[i];
  const ScopedTimer timer(&kkt_time_);
  const linear_solver::StageFactorResult factored =
      system_.Factor(zero_hessian.data(), current_.jacobian.data(), ones.data(), 0.0, 0.0);
  ++factorizations_;
  if (factored.factor.singular) return;
  system_.Solve(r.data(), zero_rows.data(), dw.data(), y.data());
  double largest = 0;
  for (double v : y) largest = std::max(largest, std::abs(v));
  if (largest <= kLargestStartMultiplier) iterate_.y = y;
}

bool Run::Initialize(const NlpIterate* warm_start) {
  const int n = form_.num_variables, m = form_.num_rows;
  const bool warm = warm_start != nullptr && warm_start->x.size() == static_cast<size_t>(n);
  // A primal-dual warm start (the caller checked the multipliers' sizes) stays where it is:
  // IPOPT's warm_start_bound_push / _frac as our IPOPT settings have them.
  const bool primal_dual = warm && !warm_start->constraint_multipliers.empty();
  const double push = primal_dual ? settings_.warm_start_push : settings_.bound_push;
  const double fraction = primal_dual ? settings_.warm_start_fraction : settings_.bound_fraction;
  iterate_.w.assign(form_.size(), 0.0);
  if (warm)
    std::copy(warm_start->x.begin(), warm_start->x.end(), iterate_.w.begin());
  else
    problem_.InitialPoint(iterate_.w.data());
  for (int i = 0; i < n; ++i) {
    if (form_.fixed[i]) iterate_.w[i] = form_.lower[i];
    else Push(i, push, fraction, &iterate_.w[i]);
  }
  std::vector<double> g(m);
  {
    const ScopedTimer timer(&evaluation_time_);
    problem_.Constraints(iterate_.w.data(), g.data());
  }
  for (int s = 0; s < form_.num_slacks(); ++s) {
    iterate_.w[n + s] = std::isfinite(g[form_.row_of_slack[s]]) ? g[form_.row_of_slack[s]] : 0.0;
    Push(n + s, push, fraction, &iterate_.w[n + s]);
  }
  iterate_.z_lower.assign(form_.size(), 0.0);
  iterate_.z_upper.assign(form_.size(), 0.0);
  hessian_.assign(problem_.HessianPattern().size(), 0.0);
  if (primal_dual) {
    // The neighbour's multipliers, a slack's from its row's (-y = z_L - z_U at a KKT point),
    // each at least warm_start_multiplier_push; mu starts at their complementarity.
    iterate_.y = warm_start->constraint_multipliers;
    for (int i = 0; i < form_.size(); ++i) {
      const double y = i < n ? 0.0 : iterate_.y[form_.row_of_slack[i - n]];
      const double lower = i < n ? warm_start->bound_multipliers_lower[i] : std::max(0.0, -y);
      const double upper = i < n ? warm_start->bound_multipliers_upper[i] : std::max(0.0, y);
      if (form_.HasLower(i)) iterate_.z_lower[i] = std::max(lower, settings_.warm_start_multiplier_push);
      if (form_.HasUpper(i)) iterate_.z_upper[i] = std::max(upper, settings_.warm_start_multiplier_push);
    }
    mu_ = AverageComplementarity(form_, iterate_);
    return Evaluate(iterate_.w, &current_);
  }
  mu_ = settings_.mu_init;
  // Bound multipliers mu / slack (IPOPT's bound_mult_init_method mu-based, as ours use).
  for (int i = 0; i < form_.size(); ++i) {
    if (form_.HasLower(i)) iterate_.z_lower[i] = mu_ / (iterate_.w[i] - form_.lower[i]);
    if (form_.HasUpper(i)) iterate_.z_upper[i] = mu_ / (form_.upper[i] - iterate_.w[i]);
  }
  if (!Evaluate(iterate_.w, &current_)) return false;
  EstimateMultipliers();
  return true;
}

bool Run::Finish(IpResult* result, SolveStatus status, const char* name, std::string message) {
  result->status = status;
  result->status_name = name;
  result->message = std::move(message);
  return true;
}

IpResult Run::Solve(const NlpIterate* warm_start) {
  const Clock::time_point start = Clock::now();
  IpResult result;
  std::string error;
  if (!BuildSlackForm(problem_, &form_, &error) || !system_.Initialize(problem_, form_, &error)) {
    Finish(&result, SolveStatus::kFailed, "Invalid_Problem_Definition", error);
    result.total_time = Seconds(start);
    return result;
  }
  const int n = form_.num_variables, m = form_.num_rows, size = form_.size();
  if (warm_start != nullptr && warm_start->x.size() != static_cast<size_t>(n))
    warm_start = nullptr;  // another discretization: start cold
  if (warm_start != nullptr && !nlp::CheckWarmStartMultipliers(*warm_start, static_cast<size_t>(n),
                                                                   static_cast<size_t>(m), &error)) {
    Finish(&result, SolveStatus::kInvalidInput, "Invalid_Warm_Start", error);
    result.total_time = Seconds(start);
    return result;
  }
  if (!Initialize(warm_start)) {
    Finish(&result, SolveStatus::kFailed, "Invalid_Number_Detected",
           "the objective, a constraint or a derivative is not finite at the starting point");
    result.total_time = Seconds(start);
    return result;
  }
  const double mu_floor =
      std::min(settings_.tolerance, settings_.complementarity_tolerance) / (kBarrierSolvedFactor + 1);
  double tau = FractionToBoundaryTau(mu_);
  const double theta_max = 1e4 * std::max(1.0, current_.theta);
  const double theta_min = 1e-4 * std::max(1.0, current_.theta);

  std::vector<double> lagrangian(size), barrier_gradient(size), r_w(size), dw(size), dy(m);
  std::vector<double> dz_lower(size, 0.0), dz_upper(size, 0.0), sigma(size, 0.0), w_trial(size);
  std::vector<double> c_correction(m), dw_correction(size), dy_correction(m);
  int corrections = 0;
  double delta_w = 0;
  bool force_barrier_decrease = false;
  // The adaptive rule's free mode, and the KKT errors of its last iterates.
  bool free_mode = settings_.adaptive_barrier;
  std::vector<double> progress_references;
  const double mu_max = kLargestBarrierFactor * std::max(mu_, AverageComplementarity(form_, iterate_));
  for (int iteration = 0;; ++iteration) {
    result.iterations = iteration;
    LagrangianGradient(&lagrangian);
    const OptimalityError optimality =
        ComputeOptimalityError(form_, iterate_, lagrangian, current_.c, 0.0);
    if (settings_.print_level > 0)
      std::fprintf(stderr,
                   "%4d %+.10e  pr %.2e  du %.2e  co %.2e  mu %.1e  dw %.1e  %s  factors %d  "
                   "soc %d\n",
                   iteration, current_.objective, optimality.primal, optimality.dual,
                   optimality.complementarity, mu_, delta_w, free_mode ? "free" : "fixed",
                   factorizations_, corrections);
    if (optimality.scaled <= settings_.tolerance && optimality.dual <= kDualToleranceUnscaled &&
        optimality.primal <= kPrimalToleranceUnscaled &&
        optimality.complementarity <= settings_.complementarity_tolerance) {
      Finish(&result, SolveStatus::kConverged, "Solve_Succeeded", "");
      break;
    }
    if (iteration >= settings_.max_iterations) {
      Finish(&result, SolveStatus::kIterationLimit, "Maximum_Iterations_Exceeded",
             util::Format("stage-ipm: iteration limit (%d) reached before convergence",
                          settings_.max_iterations));
      break;
    }
    if (settings_.deadline.has_value() && Clock::now() >= *settings_.deadline) {
      Finish(&result, SolveStatus::kTimeLimit, "Maximum_WallTime_Exceeded",
             util::Format("stopped at the time limit of %g s (--time-limit) before converging: "
                          "not a solution",
                          settings_.time_limit));
      break;
    }
    // The free mode's progress: its KKT error must fall below 0.9999 of the largest of the
    // last four free iterates' (IPOPT's adaptive_mu_globalization kkt-error).
    const double kkt_error = optimality.dual + optimality.primal + optimality.complementarity;
    const bool progressed =
        progress_references.size() < kProgressReferences ||
        kkt_error <= kProgressFactor * *std::max_element(progress_references.begin(),
                                                         progress_references.end());
    if (free_mode && !progressed) {
      // No progress in the free mode: mu is fixed from here.
      free_mode = false;
      mu_ = std::max(mu_floor, kMonotoneStartFactor * AverageComplementarity(form_, iterate_));
      tau = FractionToBoundaryTau(mu_);
      filter_.Clear();
    }
    if (free_mode) {
      progress_references.push_back(kkt_error);
      if (progress_references.size() > kProgressReferences)
        progress_references.erase(progress_references.begin());
    } else {
      // The barrier problem of mu solved well enough: back to the free mode, or (monotone
      // rule) the next mu, several if it stays solved.
      for (;;) {
        const double mu_error =
            ComputeOptimalityError(form_, iterate_, lagrangian, current_.c, mu_).scaled;
        if (mu_ <= mu_floor ||
            !(force_barrier_decrease || mu_error <= kBarrierSolvedFactor * mu_))
          break;
        force_barrier_decrease = false;
        if (settings_.adaptive_barrier) {
          free_mode = true;
          progress_references.clear();
          break;
        }
        mu_ = NextBarrier(mu_, mu_floor);
        tau = FractionToBoundaryTau(mu_);
        filter_.Clear();
      }
    }

    // The Newton step of the barrier problem.
    {
      const ScopedTimer timer(&evaluation_time_);
      problem_.HessianValues(iterate_.w.data(), 1.0, iterate_.y.data(), hessian_.data());
    }
    for (int i = 0; i < size; ++i) {
      sigma[i] = 0;
      if (form_.HasLower(i)) sigma[i] += iterate_.z_lower[i] / (iterate_.w[i] - form_.lower[i]);
      if (form_.HasUpper(i)) sigma[i] += iterate_.z_upper[i] / (form_.upper[i] - iterate_.w[i]);
    }
    {
      const ScopedTimer timer(&kkt_time_);
      const InertiaOutcome factored =
          inertia_.Factor(&system_, hessian_.data(), current_.jacobian.data(), sigma.data(), mu_);
      factorizations_ += factored.factorizations;
      if (!factored.ok) {
        Finish(&result, SolveStatus::kFailed, "Error_In_Step_Computation",
               "stage-ipm: no Hessian regularization up to 1e40 gave the KKT matrix the "
               "inertia of a descent step");
        break;
      }
      delta_w = factored.delta_w;
      if (factored.delta_c > 0) ++result.singular_iterations;
    }
    // r_w = grad phi_mu + J^T y: the Lagrangian's gradient with mu / slack for the z.
    const auto barrier_residual = [&](double mu) {
      for (int i = 0; i < size; ++i) {
        r_w[i] = lagrangian[i] + iterate_.z_lower[i] - iterate_.z_upper[i];
        if (i < n && form_.fixed[i]) continue;
        if (form_.HasLower(i)) r_w[i] -= mu / (iterate_.w[i] - form_.lower[i]);
        if (form_.HasUpper(i)) r_w[i] += mu / (form_.upper[i] - iterate_.w[i]);
      }
    };
    const auto bound_multiplier_step = [&](const std::vector<double>& step, double mu) {
      for (int i = 0; i < size; ++i) {
        if (form_.HasLower(i)) {
          const double slack = iterate_.w[i] - form_.lower[i];
          dz_lower[i] = mu / slack - iterate_.z_lower[i] - iterate_.z_lower[i] / slack * step[i];
        }
        if (form_.HasUpper(i)) {
          const double slack = form_.upper[i] - iterate_.w[i];
          dz_upper[i] = mu / slack - iterate_.z_upper[i] + iterate_.z_upper[i] / slack * step[i];
        }
      }
    };
    if (free_mode) {
      // Mehrotra's probing: the affine-scaling step (mu = 0) on the same factors, and how
      // much complementarity it would leave, set mu = (mu_aff / mu_avg)^3 mu_avg.
      barrier_residual(0.0);
      {
        const ScopedTimer timer(&kkt_time_);
        system_.Solve(r_w.data(), current_.c.data(), dw.data(), dy.data());
      }
      bound_multiplier_step(dw, 0.0);
      const double alpha_primal = PrimalStepToBoundary(form_, iterate_.w, dw, 1.0);
      const double alpha_z = DualStepToBoundary(form_, iterate_, dz_lower, dz_upper, 1.0);
      const double average = AverageComplementarity(form_, iterate_);
      const double affine = AverageComplementarityAfter(form_, iterate_, dw, alpha_primal,
                                                        dz_lower, dz_upper, alpha_z);
      mu_ = ProbingBarrier(average, affine, mu_floor, mu_max);
      tau = FractionToBoundaryTau(mu_);
      filter_.Clear();
    }
    BarrierGradient(&barrier_gradient);
    barrier_residual(mu_);
    {
      const ScopedTimer timer(&kkt_time_);
      system_.Solve(r_w.data(), current_.c.data(), dw.data(), dy.data());
    }
    bound_multiplier_step(dw, mu_);
    const double alpha_max = PrimalStepToBoundary(form_, iterate_.w, dw, tau);
    double alpha_dual = DualStepToBoundary(form_, iterate_, dz_lower, dz_upper, tau);
    double directional_derivative = 0, step_size = 0;
    for (int i = 0; i < size; ++i) {
      directional_derivative += barrier_gradient[i] * dw[i];
      step_size = std::max(step_size, std::abs(dw[i]) / (1 + std::abs(iterate_.w[i])));
    }

    // The filter line search (a tiny step is taken whole, as IPOPT does, and ends the barrier
    // problem of this mu).
    double alpha = alpha_max;
    const bool tiny = step_size < 10 * std::numeric_limits<double>::epsilon();
    if (tiny) {
      for (int i = 0; i < size; ++i) w_trial[i] = iterate_.w[i] + alpha * dw[i];
      if (!Evaluate(w_trial, &trial_)) {
        Finish(&result, SolveStatus::kFailed, "Invalid_Number_Detected",
               "stage-ipm: the functions are not finite at a tiny step");
        break;
      }
      force_barrier_decrease = true;
    } else {
      LineSearchInput input;
      input.current = {current_.theta, Barrier(iterate_.w, current_.objective)};
      input.directional_derivative = directional_derivative;
      input.alpha_max = alpha_max;
      input.theta_max = theta_max;
      input.theta_min = theta_min;
      double alpha_correction = 0;
      LineSearchOutcome searched =
          FilterLineSearch(input, &filter_, [&](double a, LineSearchPoint* point) {
            for (int i = 0; i < size; ++i) w_trial[i] = iterate_.w[i] + a * dw[i];
            if (!Evaluate(w_trial, &trial_)) return false;
            *point = {trial_.theta, Barrier(w_trial, trial_.objective)};
            if (settings_.print_level > 1)
              std::fprintf(stderr, "     trial %.3e: theta %.6e phi %.10e (theta %.6e phi %.10e gd %.3e)\n",
                           a, point->theta, point->phi, input.current.theta, input.current.phi,
                           input.directional_derivative);
            return true;
          },
          [&](int k, LineSearchPoint* point) {
            // c_soc = alpha c(w) + c(w_trial), then alpha_soc c_soc + c(w_soc): the step for
            // the constraints' second-order term (Waechter & Biegler 2006, A-5.5 to ).
            const double weight = k == 1 ? alpha_max : alpha_correction;
            const std::vector<double>& base = k == 1 ? current_.c : c_correction;
            for (int j = 0; j < m; ++j) c_correction[j] = weight * base[j] + trial_.c[j];
            {
              const ScopedTimer timer(&kkt_time_);
              system_.Solve(r_w.data(), c_correction.data(), dw_correction.data(),
                            dy_correction.data());
            }
            alpha_correction = PrimalStepToBoundary(form_, iterate_.w, dw_correction, tau);
            for (int i = 0; i < size; ++i)
              w_trial[i] = iterate_.w[i] + alpha_correction * dw_correction[i];
            if (!Evaluate(w_trial, &trial_)) return false;
            *point = {trial_.theta, Barrier(w_trial, trial_.objective)};
            return true;
          });
      if (searched.correction > 0) {
        dw.swap(dw_correction);
        dy.swap(dy_correction);
        bound_multiplier_step(dw, mu_);
        alpha_dual = DualStepToBoundary(form_, iterate_, dz_lower, dz_upper, tau);
        searched.alpha = alpha_correction;
        ++corrections;
      }
      if (!searched.accepted) {
        Finish(&result, SolveStatus::kFailed, "Restoration_Needed",
               util::Format("stage-ipm: the line search found no acceptable step (%d trials "
                            "down to alpha_min; constraint violation %.3g, mu %.1e) and this "
                            "prototype has no restoration phase",
                            searched.trials, current_.theta, mu_));
        break;
      }
      alpha = searched.alpha;
      // The accepted trial is the last one evaluated, so trial_ and w_trial hold it.
    }
    iterate_.w.swap(w_trial);
    std::swap(current_, trial_);
    for (int j = 0; j < m; ++j) iterate_.y[j] += alpha * dy[j];
    for (int i = 0; i < size; ++i) {
      iterate_.z_lower[i] += alpha_dual * dz_lower[i];
      iterate_.z_upper[i] += alpha_dual * dz_upper[i];
    }
    MoveBoundsOffTinySlacks();
    SafeguardBoundMultipliers();
    if (settings_.progress) {
      double infeasibility = 0;
      for (double c : current_.c) infeasibility = std::max(infeasibility, std::abs(c));
      settings_.progress({iteration + 1, current_.objective, infeasibility, delta_w,
                          Seconds(start)});
    }
  }

  // The NLP's multipliers: a fixed variable's from the Lagrangian's gradient.
  NlpIterate& solution = result.solution;
  solution.x.assign(iterate_.w.begin(), iterate_.w.begin() + n);
  solution.bound_multipliers_lower.assign(iterate_.z_lower.begin(), iterate_.z_lower.begin() + n);
  solution.bound_multipliers_upper.assign(iterate_.z_upper.begin(), iterate_.z_upper.begin() + n);
  solution.constraint_multipliers = iterate_.y;
  std::vector<double> stationarity(n);
  for (int i = 0; i < n; ++i) stationarity[i] = current_.gradient[i];
  const nlp::SparsityPattern& pattern = problem_.JacobianPattern();
  for (int k = 0; k < pattern.size(); ++k)
    stationarity[pattern.cols[k]] += current_.jacobian[k] * iterate_.y[pattern.rows[k]];
  for (int i = 0; i < n; ++i)
    if (form_.fixed[i]) {
      solution.bound_multipliers_lower[i] = std::max(0.0, stationarity[i]);
      solution.bound_multipliers_upper[i] = std::max(0.0, -stationarity[i]);
    }
  result.objective = current_.objective;
  result.factorizations = factorizations_;
  result.second_order_corrections = corrections;
  result.evaluation_time = evaluation_time_;
  result.kkt_time = kkt_time_;
  result.total_time = Seconds(start);
  return result;
}

}  // namespace

IpResult SolveWithStageIpm(const nlp::Problem& problem, const IpSettings& settings,
                           const NlpIterate* warm_start) {
  Run run(problem, settings);
  return run.Solve(warm_start);
}

}  // namespace stsopt::ip_algorithm
