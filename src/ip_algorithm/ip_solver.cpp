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

class Run : private TrialPoints {
 public:
  Run(const nlp::Problem& problem, const IpSettings& settings)
      : problem_(problem), settings_(settings) {}

  IpResult Solve(const NlpIterate* warm_start);

 private:
  // The slack form, the system's analysis and the starting point; false (and `result`'s
  // status) when the solve cannot start.
  bool Start(const NlpIterate* warm_start, IpResult* result);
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
  void PrintIteration(int iteration, const OptimalityError& optimality) const;
  // Converged, or out of iterations or time: true (and `result`'s status) when the loop ends.
  bool Stopped(int iteration, const OptimalityError& optimality, IpResult* result) const;
  void UpdateBarrier(const OptimalityError& optimality);
  void BarrierChanged();  // tau and the filter follow mu
  // The Hessian, Sigma and the inertia-corrected factors; false (and `result`) when none.
  bool FactorNewtonSystem(IpResult* result);
  // dw, dy and dz of the barrier problem of mu on the last factors.
  void ComputeNewtonStep(double mu);
  void ProbeBarrier();  // the free mode's mu
  // The filter line search along the Newton step into w_trial_ and trial_, and the dual
  // step; false (and `result`) when it found none.
  bool SearchStep(IpResult* result, double* alpha, double* alpha_dual);
  void TakeStep(double alpha, double alpha_dual);
  void SafeguardBoundMultipliers();
  void MoveBoundsOffTinySlacks();
  NlpIterate NlpSolution() const;  // the NLP's x and multipliers at the iterate
  // Sets `result`'s status, name and message.
  void Finish(IpResult* result, SolveStatus status, const char* name, std::string message) const;

  // TrialPoints, for the line search.
  bool EvaluateTrial(const std::vector<double>& w, LineSearchPoint* point) override;
  const std::vector<double>& LastConstraints() const override { return trial_.c; }
  void SolveForConstraints(const std::vector<double>& c, std::vector<double>* dw,
                           std::vector<double>* dy) override;

  const nlp::Problem& problem_;
  const IpSettings& settings_;
  SlackForm form_;
  AugmentedSystem system_;
  InertiaCorrection inertia_;
  Filter filter_;
  BarrierMode barrier_;
  IpIterate iterate_;
  PointValues current_, trial_;
  std::vector<double> hessian_;
  double mu_ = 0, tau_ = 0;
  double theta_max_ = 0, theta_min_ = 0;  // of the line search, from the start's theta
  // The Newton step: r_w, the bound terms and the directions, per entry of w or per row.
  std::vector<double> lagrangian_, barrier_gradient_, r_w_, sigma_, dw_, dy_, dz_lower_, dz_upper_;
  std::vector<double> w_trial_;
  double delta_w_ = 0;
  double evaluation_time_ = 0, kkt_time_ = 0;
  int factorizations_ = 0, corrections_ = 0;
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

void Run::Finish(IpResult* result, SolveStatus status, const char* name,
                 std::string message) const {
  result->status = status;
  result->status_name = name;
  result->message = std::move(message);
}

bool Run::EvaluateTrial(const std::vector<double>& w, LineSearchPoint* point) {
  if (!Evaluate(w, &trial_)) return false;
  *point = {trial_.theta, Barrier(w, trial_.objective)};
  return true;
}

void Run::SolveForConstraints(const std::vector<double>& c, std::vector<double>* dw,
                              std::vector<double>* dy) {
  const ScopedTimer timer(&kkt_time_);
  system_.Solve(r_w_.data(), c.data(), dw->data(), dy->data());
}

bool Run::Start(const NlpIterate* warm_start, IpResult* result) {
  std::string error;
  if (!BuildSlackForm(problem_, &form_, &error) || !system_.Initialize(problem_, form_, &error)) {
    Finish(result, SolveStatus::kFailed, "Invalid_Problem_Definition", error);
    return false;
  }
  const int n = form_.num_variables, m = form_.num_rows, size = form_.size();
  if (warm_start != nullptr && warm_start->x.size() != static_cast<size_t>(n))
    warm_start = nullptr;  // another discretization: start cold
  if (warm_start != nullptr &&
      !nlp::CheckWarmStartMultipliers(*warm_start, static_cast<size_t>(n), static_cast<size_t>(m),
                                      &error)) {
    Finish(result, SolveStatus::kInvalidInput, "Invalid_Warm_Start", error);
    return false;
  }
  if (!Initialize(warm_start)) {
    Finish(result, SolveStatus::kFailed, "Invalid_Number_Detected",
           "the objective, a constraint or a derivative is not finite at the starting point");
    return false;
  }
  barrier_.Start(settings_.adaptive_barrier, settings_.tolerance,
                 settings_.complementarity_tolerance, mu_, AverageComplementarity(form_, iterate_));
  tau_ = FractionToBoundaryTau(mu_);
  theta_max_ = 1e4 * std::max(1.0, current_.theta);
  theta_min_ = 1e-4 * std::max(1.0, current_.theta);
  for (auto* v : {&lagrangian_, &r_w_, &dw_, &w_trial_}) v->resize(size);
  for (auto* v : {&sigma_, &dz_lower_, &dz_upper_}) v->assign(size, 0.0);
  dy_.resize(m);
  return true;
}

void Run::PrintIteration(int iteration, const OptimalityError& optimality) const {
  if (settings_.print_level <= 0) return;
  std::fprintf(stderr,
               "%4d %+.10e  pr %.2e  du %.2e  co %.2e  mu %.1e  dw %.1e  %s  factors %d  "
               "soc %d\n",
               iteration, current_.objective, optimality.primal, optimality.dual,
               optimality.complementarity, mu_, delta_w_, barrier_.free() ? "free" : "fixed",
               factorizations_, corrections_);
}

bool Run::Stopped(int iteration, const OptimalityError& optimality, IpResult* result) const {
  if (optimality.scaled <= settings_.tolerance && optimality.dual <= kDualToleranceUnscaled &&
      optimality.primal <= kPrimalToleranceUnscaled &&
      optimality.complementarity <= settings_.complementarity_tolerance) {
    Finish(result, SolveStatus::kConverged, "Solve_Succeeded", "");
    return true;
  }
  if (iteration >= settings_.max_iterations) {
    Finish(result, SolveStatus::kIterationLimit, "Maximum_Iterations_Exceeded",
           util::Format("stage-ipm: iteration limit (%d) reached before convergence",
                        settings_.max_iterations));
    return true;
  }
  if (settings_.deadline.has_value() && Clock::now() >= *settings_.deadline) {
    Finish(result, SolveStatus::kTimeLimit, "Maximum_WallTime_Exceeded",
           util::Format("stopped at the time limit of %g s (--time-limit) before converging: "
                        "not a solution",
                        settings_.time_limit));
    return true;
  }
  return false;
}

void Run::BarrierChanged() {
  tau_ = FractionToBoundaryTau(mu_);
  filter_.Clear();
}

void Run::UpdateBarrier(const OptimalityError& optimality) {
  const double kkt_error = optimality.dual + optimality.primal + optimality.complementarity;
  const auto barrier_error = [&](double mu) {
    return ComputeOptimalityError(form_, iterate_, lagrangian_, current_.c, mu).scaled;
  };
  if (barrier_.Update(kkt_error, AverageComplementarity(form_, iterate_), barrier_error, &mu_))
    BarrierChanged();
}

bool Run::FactorNewtonSystem(IpResult* result) {
  {
    const ScopedTimer timer(&evaluation_time_);
    problem_.HessianValues(iterate_.w.data(), 1.0, iterate_.y.data(), hessian_.data());
  }
  BoundTerms(form_, iterate_, &sigma_);
  const ScopedTimer timer(&kkt_time_);
  const InertiaOutcome factored =
      inertia_.Factor(&system_, hessian_.data(), current_.jacobian.data(), sigma_.data(), mu_);
  factorizations_ += factored.factorizations;
  if (!factored.ok) {
    Finish(result, SolveStatus::kFailed, "Error_In_Step_Computation",
           "stage-ipm: no Hessian regularization up to 1e40 gave the KKT matrix the "
           "inertia of a descent step");
    return false;
  }
  delta_w_ = factored.delta_w;
  if (factored.delta_c > 0) ++result->singular_iterations;
  return true;
}

void Run::ComputeNewtonStep(double mu) {
  BarrierResidual(form_, iterate_, lagrangian_, mu, &r_w_);
  {
    const ScopedTimer timer(&kkt_time_);
    system_.Solve(r_w_.data(), current_.c.data(), dw_.data(), dy_.data());
  }
  BoundMultiplierStep(form_, iterate_, dw_, mu, &dz_lower_, &dz_upper_);
}

void Run::ProbeBarrier() {
  // Mehrotra's probing: the affine-scaling step (mu = 0) on the same factors, and how much
  // complementarity it would leave, set mu = (mu_aff / mu_avg)^3 mu_avg.
  ComputeNewtonStep(0.0);
  const double alpha_primal = PrimalStepToBoundary(form_, iterate_.w, dw_, 1.0);
  const double alpha_z = DualStepToBoundary(form_, iterate_, dz_lower_, dz_upper_, 1.0);
  const double average = AverageComplementarity(form_, iterate_);
  const double affine = AverageComplementarityAfter(form_, iterate_, dw_, alpha_primal,
                                                    dz_lower_, dz_upper_, alpha_z);
  mu_ = barrier_.Probed(average, affine);
  BarrierChanged();
}

bool Run::SearchStep(IpResult* result, double* alpha, double* alpha_dual) {
  BarrierGradient(&barrier_gradient_);
  LineSearchInput input;
  input.current = {current_.theta, Barrier(iterate_.w, current_.objective)};
  for (int i = 0; i < form_.size(); ++i)
    input.directional_derivative += barrier_gradient_[i] * dw_[i];
  input.alpha_max = PrimalStepToBoundary(form_, iterate_.w, dw_, tau_);
  input.theta_max = theta_max_;
  input.theta_min = theta_min_;
  *alpha_dual = DualStepToBoundary(form_, iterate_, dz_lower_, dz_upper_, tau_);
  const SearchDirection direction{&iterate_.w, &current_.c, &dw_, &dy_, tau_};
  const LineSearchOutcome searched = SearchAlongStep(
      input, direction, form_, settings_.print_level > 1, &filter_, this, &w_trial_);
  if (searched.tiny && !searched.accepted) {
    Finish(result, SolveStatus::kFailed, "Invalid_Number_Detected",
           "stage-ipm: the functions are not finite at a tiny step");
    return false;
  }
  if (!searched.accepted) {
    Finish(result, SolveStatus::kFailed, "Restoration_Needed",
           util::Format("stage-ipm: the line search found no acceptable step (%d trials "
                        "down to alpha_min; constraint violation %.3g, mu %.1e) and "
                        "this prototype has no restoration phase",
                        searched.trials, current_.theta, mu_));
    return false;
  }
  // A tiny step ends the barrier problem of this mu, as in IPOPT.
  if (searched.tiny) barrier_.EndBarrierProblem();
  if (searched.correction > 0) {
    // The step is the correction's now: its dz, and its dual step.
    BoundMultiplierStep(form_, iterate_, dw_, mu_, &dz_lower_, &dz_upper_);
    *alpha_dual = DualStepToBoundary(form_, iterate_, dz_lower_, dz_upper_, tau_);
    ++corrections_;
  }
  *alpha = searched.alpha;
  return true;
}

void Run::TakeStep(double alpha, double alpha_dual) {
  // The accepted trial is the last one evaluated, so trial_ and w_trial_ hold it.
  iterate_.w.swap(w_trial_);
  std::swap(current_, trial_);
  for (int j = 0; j < form_.num_rows; ++j) iterate_.y[j] += alpha * dy_[j];
  for (int i = 0; i < form_.size(); ++i) {
    iterate_.z_lower[i] += alpha_dual * dz_lower_[i];
    iterate_.z_upper[i] += alpha_dual * dz_upper_[i];
  }
  MoveBoundsOffTinySlacks();
  SafeguardBoundMultipliers();
}

NlpIterate Run::NlpSolution() const {
  // The NLP's multipliers: a fixed variable's from the Lagrangian's gradient.
  const int n = form_.num_variables;
  NlpIterate solution;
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
  return solution;
}

// The outline of Waechter & Biegler 2006's Algorithm A (without its restoration phase).
IpResult Run::Solve(const NlpIterate* warm_start) {
  const Clock::time_point start = Clock::now();
  IpResult result;
  if (!Start(warm_start, &result)) {
    result.total_time = Seconds(start);
    return result;
  }
  for (int iteration = 0;; ++iteration) {
    result.iterations = iteration;
    // Every iterate, the start (0) and the last included, as IPOPT's intermediate callback;
    // delta_w_ is the regularization of the step that led here (0 at the start).
    if (settings_.progress) {
      double infeasibility = 0;
      for (double c : current_.c) infeasibility = std::max(infeasibility, std::abs(c));
      settings_.progress({iteration, current_.objective, infeasibility, delta_w_, Seconds(start)});
    }
    LagrangianGradient(&lagrangian_);
    const OptimalityError optimality =
        ComputeOptimalityError(form_, iterate_, lagrangian_, current_.c, 0.0);
    PrintIteration(iteration, optimality);
    if (Stopped(iteration, optimality, &result)) break;
    UpdateBarrier(optimality);
    if (!FactorNewtonSystem(&result)) break;
    if (barrier_.free()) ProbeBarrier();
    ComputeNewtonStep(mu_);
    double alpha = 0, alpha_dual = 0;
    if (!SearchStep(&result, &alpha, &alpha_dual)) break;
    TakeStep(alpha, alpha_dual);
  }
  result.solution = NlpSolution();
  result.objective = current_.objective;
  result.factorizations = factorizations_;
  result.second_order_corrections = corrections_;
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
