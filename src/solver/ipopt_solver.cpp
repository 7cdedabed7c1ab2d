#include "solver/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "nlp/warm_start.h"
#include "solver/kkt_backend.h"
#include "util/format.h"

namespace stsopt::solver {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using Clock = std::chrono::steady_clock;

// IPOPT's default nlp_lower_bound_inf / nlp_upper_bound_inf are -1e19 / 1e19.
double ToIpoptBound(double value) {
  if (value == -INFINITY) return -1e20;
  if (value == INFINITY) return 1e20;
  return value;
}


class TnlpAdapter : public Ipopt::TNLP {
 public:
  TnlpAdapter(const nlp::Problem& problem, const NlpIterate* warm_start, IpoptResult* result,
              const std::function<void(const SolveProgress&)>& progress,
              std::optional<Clock::time_point> deadline, int stall_iterations)
      : problem_(problem),
        warm_start_(warm_start),
        result_(result),
        progress_(progress),
        deadline_(deadline),
        stall_iterations_(stall_iterations) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac_g = problem_.JacobianPattern().size();
    nnz_h_lag = problem_.HessianPattern().size();
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    problem_.VariableBounds(x_l, x_u);
    problem_.ConstraintBounds(g_l, g_u);
    for (Index i = 0; i < n; ++i) x_l[i] = ToIpoptBound(x_l[i]), x_u[i] = ToIpoptBound(x_u[i]);
    for (Index j = 0; j < m; ++j) g_l[j] = ToIpoptBound(g_l[j]), g_u[j] = ToIpoptBound(g_u[j]);
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index, bool init_lambda, Number* lambda) override {
    const bool warm = warm_start_ != nullptr;
    if (init_x) {
      if (warm) std::copy(warm_start_->x.begin(), warm_start_->x.end(), x);
      else problem_.InitialPoint(x);
    }
    // IPOPT asks for multipliers only with warm_start_init_point=yes, which SolveWithIpopt sets
    // only when the warm start has all of them (sizes checked there); an expert option can
    // still force it for a primal-only start.
    if ((init_z || init_lambda) && !(warm && nlp::HasMultipliers(*warm_start_))) {
      duals_missing_ = true;
      return false;
    }
    if (init_z) {
      std::copy(warm_start_->bound_multipliers_lower.begin(),
                warm_start_->bound_multipliers_lower.end(), z_L);
      std::copy(warm_start_->bound_multipliers_upper.begin(),
                warm_start_->bound_multipliers_upper.end(), z_U);
    }
    if (init_lambda)
      std::copy(warm_start_->constraint_multipliers.begin(),
                warm_start_->constraint_multipliers.end(), lambda);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    const Timer timer(this);
    obj_value = problem_.Objective(x);
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    const Timer timer(this);
    problem_.ObjectiveGradient(x, grad_f);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    const Timer timer(this);
    problem_.Constraints(x, g);
    for (Index j = 0; j < m; ++j)
      if (!std::isfinite(g[j])) return false;  // IPOPT then backtracks
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    const Timer timer(this);
    if (values == nullptr) {
      const nlp::SparsityPattern& p = problem_.JacobianPattern();
      for (Index k = 0; k < nele_jac; ++k) iRow[k] = p.rows[k], jCol[k] = p.cols[k];
    } else {
      problem_.JacobianValues(x, values);
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    const Timer timer(this);
    if (values == nullptr) {
      const nlp::SparsityPattern& p = problem_.HessianPattern();
      for (Index k = 0; k < nele_hess; ++k) iRow[k] = p.rows[k], jCol[k] = p.cols[k];
    } else {
      problem_.HessianValues(x, obj_factor, lambda, values);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    NlpIterate& s = result_->solution;
    s.x.assign(x, x + n);
    s.bound_multipliers_lower.assign(z_L, z_L + n);
    s.bound_multipliers_upper.assign(z_U, z_U + n);
    s.constraint_multipliers.assign(lambda, lambda + m);
    result_->objective = obj_value;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iteration, Number objective,
                             Number infeasibility, Number, Number, Number, Number regularization,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    const Clock::time_point now = Clock::now();
    if (progress_) {
      progress_({iteration, objective, infeasibility, regularization,
                 std::chrono::duration<double>(now - started_).count()});
    }
    // Returning false makes IPOPT stop cleanly (User_Requested_Stop) with its current point.
    if (deadline_.has_value() && now >= *deadline_) {
      timed_out_ = true;
      return false;
    }
    if (stall_iterations_ > 0 && regularization >= kStallRegularization &&
        ++struggling_iterations_ >= stall_iterations_) {
      stalled_ = true;
      return false;
    }
    return true;
  }

  bool timed_out() const { return timed_out_; }
  bool stalled() const { return stalled_; }

  double evaluation_seconds() const { return evaluation_seconds_; }
  bool duals_missing() const { return duals_missing_; }

 private:
  struct Timer {
    explicit Timer(TnlpAdapter* owner) : owner(owner), start(Clock::now()) {}
    ~Timer() { owner->evaluation_seconds_ += std::chrono::duration<double>(Clock::now() - start).count(); }
    TnlpAdapter* owner;
    Clock::time_point start;
  };

  const nlp::Problem& problem_;
  const NlpIterate* warm_start_;
  IpoptResult* result_;
  const std::function<void(const SolveProgress&)>& progress_;
  const std::optional<Clock::time_point> deadline_;
  bool timed_out_ = false;
  const int stall_iterations_;
  int struggling_iterations_ = 0;
  bool stalled_ = false;
  const Clock::time_point started_ = Clock::now();
  double evaluation_seconds_ = 0.0;
  bool duals_missing_ = false;
};

const char* StatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Status";
}

void Classify(Ipopt::ApplicationReturnStatus status, IpoptResult* result) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      result->status = SolveStatus::kConverged;
      break;
    case Ipopt::Solved_To_Acceptable_Level:
      // IPOPT's acceptable_tol and acceptable_compl_inf_tol are about 100x looser than the
      // tolerances this program argues for: a point there is not reported as a solution.
      result->status = SolveStatus::kAcceptable;
      result->message = "IPOPT stopped at its acceptable level (acceptable_tol, about 100x "
                        "looser than tol) without meeting tol and compl_inf_tol: not a solution; "
                        "--ipopt-option acceptable_iter=0 keeps IPOPT going toward tol";
      break;
    case Ipopt::Infeasible_Problem_Detected:
      result->status = SolveStatus::kInfeasible;
      result->message =
          "IPOPT converged to a point of locally minimal infeasibility: the limits, stacks and "
          "end points may admit no motion; check that the free band above every stack is "
          "reachable within the rope and sway limits";
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      result->status = SolveStatus::kIterationLimit;
      result->message = "iteration limit reached before convergence: raise --ipopt-option "
                        "max_iter=..., or refine the problem gradually";
      break;
    default:
      result->status = SolveStatus::kFailed;
      result->message = "IPOPT stopped without a solution";
      break;
  }
}

// Parses `text` whole as T; false when anything is left over.
template <class T>
bool ParseWhole(const std::string& text, T* value) {
  std::istringstream in(text);
  in >> *value;
  return !in.fail() && (in >> std::ws).eof();
}

bool ApplyOption(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value,
                 std::string* error) {
  Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(option)) {
    *error = "ipopt option '" + name + "': no such IPOPT option";
    return false;
  }
  bool ok = false;
  switch (option->Type()) {
    case Ipopt::OT_Number: {
      double number;
      ok = ParseWhole(value, &number) && app.Options()->SetNumericValue(name, number);
      break;
    }
    case Ipopt::OT_Integer: {
      long integer;
      ok = ParseWhole(value, &integer) && app.Options()->SetIntegerValue(name, Index(integer));
      break;
    }
    default:
      ok = app.Options()->SetStringValue(name, value);
      break;
  }
  if (!ok) *error = "ipopt option '" + name + "': invalid value '" + value + "'";
  return ok;
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> MakeApplication() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(false);
  return app;
}


// A warm point moved off its bounds by at most 1e-6 (absolute) or 1e-9 of the bound's range,
// its slacks alike: `prefix` "" for a primal-only start, "warm_start_" for a primal-dual one.
void PushLittle(Ipopt::OptionsList* options, const std::string& prefix) {
  options->SetNumericValue(prefix + "bound_push", 1e-6);
  options->SetNumericValue(prefix + "bound_frac", 1e-9);
  options->SetNumericValue(prefix + "slack_bound_push", 1e-6);
  options->SetNumericValue(prefix + "slack_bound_frac", 1e-9);
}

}  // namespace

bool ValidateIpoptOptions(const std::map<std::string, std::string>& options, std::string* error) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = MakeApplication();
  app->Options()->SetIntegerValue("print_level", 0);
  for (const auto& [name, value] : options)
    if (!ApplyOption(*app, name, value, error)) return false;
  return true;
}

IpoptResult RunIpopt(const nlp::Problem& problem, const IpoptSettings& settings,
                     const NlpIterate* warm_start) {
  IpoptResult result;
  const size_t n = problem.num_variables(), m = problem.num_constraints();
  if (warm_start != nullptr && warm_start->x.size() != n)
    warm_start = nullptr;  // a different discretization: start cold
  if (warm_start != nullptr &&
      !nlp::CheckWarmStartMultipliers(*warm_start, n, m, &result.message)) {
    result.status = SolveStatus::kInvalidInput;
    result.status_name = "Invalid_Warm_Start";
    return result;
  }
  const bool primal_dual_start = warm_start != nullptr && nlp::HasMultipliers(*warm_start);

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = MakeApplication();
  Ipopt::OptionsList& options = *app->Options();
  options.SetStringValue("sb", "yes");  // no banner
  options.SetIntegerValue("print_level", settings.print_level);
  options.SetIntegerValue("max_iter", settings.max_iterations);
  options.SetNumericValue("tol", settings.tolerance);
  options.SetNumericValue("compl_inf_tol", settings.complementarity_tolerance);
  options.SetStringValue("hessian_approximation", "exact");
  ConfigureKktSolver(settings.backend, &options);
  options.SetStringValue("mu_strategy", "adaptive");
  // The guess is already well inside its bounds; pushing it further (default 1e-2) costs the
  // paper problem a third more iterations.
  options.SetNumericValue("bound_push", 1e-4);
  // IPOPT relaxes every bound by 1e-8 of its size and, by default, projects the final point
  // back onto the original bounds: that moves a node resting on a stack bound by up to 1e-8 of
  // the bound without its neighbours, a collocation defect of ~1e-6 (scaled) on a 70 m move.
  // Keep the converged point as it is; it is within 1e-8 (relative) of every bound.
  options.SetStringValue("honor_original_bounds", "no");
  // Bound multipliers mu / slack rather than 1 at the start. In the scaled NLP the constant
  // 1 left the paper with a 2 cm margin (limits.clearance) at the iteration limit; mu-based
  // converges there in 180. Six cold solves (the paper at alpha 0.5, 0.99, 0.01; a 40 t crane
  // at 0.5, 0.99, 0.1) take 890 iterations in all against 821, none failing.
  options.SetStringValue("bound_mult_init_method", "mu-based");
  if (warm_start != nullptr && !primal_dual_start) {
    // The primal point alone: IPOPT estimates the constraint multipliers by least squares;
    // small pushes keep the point where it is, and bound multipliers mu / slack (not 1) make
    // it near-complementary for a small mu. Measured from the converged neighbour on the paper
    // (N 100; 7 pairs from 0.5 -> 0.5 to 0.02 -> 0.01): 652 iterations with IPOPT's defaults
    // for these, 273 with these (8 for the same alpha; mu_init 1e-6: 309, 1e-8: 293).
    PushLittle(&options, "");
    options.SetStringValue("bound_mult_init_method", "mu-based");
    options.SetNumericValue("mu_init", 1e-7);
  }
  if (primal_dual_start) {
    // Continuation from a neighbouring solution: keep the iterate close to where it is.
    // mu_init does nothing here: the adaptive rule takes its first mu from the warm point
    // (1e-1 to 1e-9 give bit-identical solves). What does take effect, measured on the hard
    // ends of the paper's sweep (alpha 0.01-0.13 + 0.87-0.99, steps of 0.01, iterations in
    // all, the two cold starts included): the adaptive rule as for a cold start 885 + 418 =
    // 1303; never falling back to the monotone mode 782 + 280 = 1062; that and mu capped at
    // 1e-4, 769 + 272 = 1041; the kkt-error globalization 1116; the monotone rule from
    // mu_init 1e-7 / 1e-6 / 1e-5 / 1e-4: 1350 / 2086 / 2372 / 2269.
    options.SetStringValue("warm_start_init_point", "yes");
    PushLittle(&options, "warm_start_");
    options.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    options.SetNumericValue("mu_max", 1e-4);
  }
  if (primal_dual_start || settings.never_monotone_barrier)
    options.SetStringValue("adaptive_mu_globalization", "never-monotone-mode");
  for (const auto& [name, value] : settings.options) {
    if (!ApplyOption(*app, name, value, &result.message)) {
      result.status = SolveStatus::kInvalidInput;
      result.status_name = "Invalid_Option";
      return result;
    }
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = SolveStatus::kInvalidInput;
    result.status_name = "Invalid_Option";
    result.message = "IPOPT could not be initialized with these options";
    return result;
  }

  Ipopt::SmartPtr<TnlpAdapter> adapter =
      new TnlpAdapter(problem, warm_start, &result, settings.progress, settings.deadline,
                      settings.stall_iterations);
  const Clock::time_point start = Clock::now();
  const KktSolverSession kkt_session(settings.backend, problem);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(GetRawPtr(adapter));
  result.total_time = std::chrono::duration<double>(Clock::now() - start).count();
  result.evaluation_time = adapter->evaluation_seconds();
  if (Ipopt::IsValid(app->IpoptDataObject()))
    result.kkt_time =
        app->IpoptDataObject()->TimingStats().PDSystemSolverTotal().TotalWallclockTime();
  result.status_name = StatusName(status);
  Classify(status, &result);
  if (adapter->timed_out()) {
    result.status = SolveStatus::kTimeLimit;
    result.message = util::Format("stopped at the time limit of %g s (--time-limit) before converging: "
                            "not a solution; allow more time, or start from a nearby solution",
                            settings.time_limit);
  }
  if (adapter->stalled()) {
    result.stalled = true;
    result.message = util::Format("IPOPT stalled: its Hessian regularization reached %g in %d "
                                  "iterations (a healthy solve stays at or below 1e3)",
                                  kStallRegularization, settings.stall_iterations);
  }
  if (adapter->duals_missing())
    result.message = "warm_start_init_point=yes needs the warm start's multipliers, and it has "
                     "none: drop that option for a primal-only warm start";
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  return result;
}

}  // namespace stsopt::solver
