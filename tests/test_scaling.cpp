// The NLP's scaling: nlp::ScaledProblem applies it correctly (finite differences, round trips),
// and the transcription's scales make a scenario restated in other units, or a geometrically
// similar crane, the same problem for the solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "nlp/scaled_problem.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"
#include "lossy_drives.h"

namespace stsopt {
namespace {

// `scenario` written with a length unit of `L` m, a mass unit of `M` kg and a time unit of
// `T` s: the same crane and move, other numbers.
Scenario Restated(Scenario s, double L, double M, double T) {
  const double force = M * L / (T * T), energy = force * L, speed = L / T, power = energy / T;
  s.crane.trolley_mass /= M;
  s.crane.payload_mass /= M;
  s.crane.gravity *= T * T / L;
  s.rail_height /= L;
  s.start.x /= L, s.start.depth /= L, s.end.x /= L, s.end.depth /= L;
  s.start.vertical_travel /= L, s.end.vertical_travel /= L;
  for (Stack& stack : s.stacks) stack.from /= L, stack.to /= L, stack.height /= L;
  Limits& limits = s.limits;
  limits.min_depth /= L;
  limits.clearance /= L;
  limits.rope_length.min /= L, limits.rope_length.max /= L;
  limits.trolley_force.min /= force, limits.trolley_force.max /= force;
  limits.hoist_force.min /= force, limits.hoist_force.max /= force;
  for (std::optional<double>* limit : {&limits.trolley_speed, &limits.hoist_speed})
    if (*limit) **limit /= speed;
  for (std::optional<double>* limit :
       {&limits.trolley_power, &limits.hoist_power, &limits.grid_power})
    if (*limit) **limit /= power;
  if (s.container.has_value()) s.container->width /= L, s.container->height /= L;
  s.objective.time_scale /= T;
  s.objective.energy_scale /= energy;
  s.drives.speed_loop_bandwidth *= T;  // rad/s, in the new time unit
  s.objective.peak_weight /= T;         // J/W = s
  for (DriveTrain* train : {&s.drives.trolley, &s.drives.hoist}) {
    train->copper_loss /= power / (force * force);  // W/N^2
    train->friction.coulomb /= force;
    train->friction.viscous /= force / speed;
    train->friction.smoothing_speed /= speed;
    train->inertia /= M;
  }
  s.drives.auxiliary_power /= power;
  if (s.drives.storage) {
    DcBusStorage& store = *s.drives.storage;
    store.capacity /= energy, store.power /= power, store.initial_charge /= energy;
    if (store.final_charge) *store.final_charge /= energy;
  }
  return s;
}

Scenario Small(Scenario s) {
  s.discretization.intervals = 20;
  return s;
}

// The paper with every drive limit set, tight enough that the initial guess is slowed by them.
Scenario DriveLimited(Scenario s) {
  s.limits.trolley_speed = 0.5, s.limits.hoist_speed = 0.2;
  s.limits.trolley_power = 0.3, s.limits.hoist_power = 0.4, s.limits.grid_power = 0.5;
  return s;
}

struct Evaluation {
  std::vector<double> lower, upper, row_lower, row_upper, x0, gradient, g, jacobian, hessian;
  double f = 0.0;
};

Evaluation Evaluate(const nlp::Problem& p) {
  Evaluation e;
  const int n = p.num_variables(), m = p.num_constraints();
  e.lower.resize(n), e.upper.resize(n), e.row_lower.resize(m), e.row_upper.resize(m);
  e.x0.resize(n), e.gradient.resize(n), e.g.resize(m);
  p.VariableBounds(e.lower.data(), e.upper.data());
  p.ConstraintBounds(e.row_lower.data(), e.row_upper.data());
  p.InitialPoint(e.x0.data());
  e.f = p.Objective(e.x0.data());
  p.ObjectiveGradient(e.x0.data(), e.gradient.data());
  p.Constraints(e.x0.data(), e.g.data());
  e.jacobian.resize(p.JacobianPattern().size());
  p.JacobianValues(e.x0.data(), e.jacobian.data());
  std::vector<double> multipliers(m);
  for (int j = 0; j < m; ++j) multipliers[j] = std::sin(1.0 + j);  // any fixed weights
  e.hessian.resize(p.HessianPattern().size());
  p.HessianValues(e.x0.data(), 0.7, multipliers.data(), e.hessian.data());
  return e;
}

void ExpectSame(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  double worst = 0.0;
  size_t where = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::isinf(a[i]) || std::isinf(b[i])) {
      EXPECT_EQ(a[i], b[i]) << what << " " << i;
      continue;
    }
    const double error = std::fabs(a[i] - b[i]) / std::max(1.0, std::fabs(a[i]));
    if (error > worst) worst = error, where = i;
  }
  EXPECT_LT(worst, 1e-9) << what << ": entry " << where << ": " << a[where] << " vs " << b[where];
}

void ExpectSameScaledProblem(const Scenario& a, const Scenario& b) {
  const transcription::CollocationProblem pa(a), pb(b);
  const nlp::ScaledProblem sa(pa, pa.scaling()), sb(pb, pb.scaling());
  const Evaluation ea = Evaluate(sa), eb = Evaluate(sb);
  ExpectSame(ea.lower, eb.lower, "variable lower bounds");
  ExpectSame(ea.upper, eb.upper, "variable upper bounds");
  ExpectSame(ea.row_lower, eb.row_lower, "row lower bounds");
  ExpectSame(ea.row_upper, eb.row_upper, "row upper bounds");
  ExpectSame(ea.x0, eb.x0, "initial point");
  ExpectSame({ea.f}, {eb.f}, "objective");
  ExpectSame(ea.gradient, eb.gradient, "objective gradient");
  ExpectSame(ea.g, eb.g, "constraints");
  ExpectSame(ea.jacobian, eb.jacobian, "Jacobian");
  ExpectSame(ea.hessian, eb.hessian, "Hessian");
}

// The largest difference between Jacobian column i at x and its central finite difference.
double ColumnError(const nlp::ScaledProblem& scaled, const std::vector<double>& x,
                   const std::vector<double>& jacobian, int i) {
  const int m = scaled.num_constraints();
  const double step = 1e-6 * std::max(1.0, std::fabs(x[i]));
  std::vector<double> xp = x, xm = x, g_plus(m), g_minus(m);
  xp[i] += step, xm[i] -= step;
  scaled.Constraints(xp.data(), g_plus.data());
  scaled.Constraints(xm.data(), g_minus.data());
  std::vector<double> column(m, 0.0);
  const nlp::SparsityPattern& pattern = scaled.JacobianPattern();
  for (int k = 0; k < pattern.size(); ++k)
    if (pattern.cols[k] == i) column[pattern.rows[k]] += jacobian[k];
  double worst = 0.0;
  for (int j = 0; j < m; ++j)
    worst = std::max(worst, std::fabs((g_plus[j] - g_minus[j]) / (2 * step) - column[j]));
  return worst;
}

TEST(ScaledProblem, JacobianAndGradientMatchFiniteDifferencesOfTheScaledFunctions) {
  const Scenario scenario = Small(Restated(PaperScenario(kSpatialPhases), 0.02, 1e-3, 1.0));  // 50x, in g
  const transcription::CollocationProblem problem(scenario);
  const nlp::ScaledProblem scaled(problem, problem.scaling());
  const int n = scaled.num_variables();
  std::vector<double> x(n), gradient(n);
  scaled.InitialPoint(x.data());
  std::vector<double> jacobian(scaled.JacobianPattern().size());
  scaled.JacobianValues(x.data(), jacobian.data());
  scaled.ObjectiveGradient(x.data(), gradient.data());
  // Dense finite-difference columns of the scaled rows, compared entry by entry.
  double worst = 0.0;
  for (int i = 0; i < n; i += 7) {
    worst = std::max(worst, ColumnError(scaled, x, jacobian, i));
    const double step = 1e-6 * std::max(1.0, std::fabs(x[i]));
    std::vector<double> xp = x, xm = x;
    xp[i] += step, xm[i] -= step;
    const double df = (scaled.Objective(xp.data()) - scaled.Objective(xm.data())) / (2 * step);
    EXPECT_NEAR(df, gradient[i], 1e-7);
  }
  EXPECT_LT(worst, 1e-6);
}

// The store's rows (bilinear in its powers and the interval times) and the grid rows it
// joins, at a point where it charges and discharges.
TEST(ScaledProblem, TheStoresJacobianMatchesFiniteDifferences) {
  Scenario scenario = Small(DriveLimited(PaperScenario(kSpatialPhases)));
  DcBusStorage store;
  store.capacity = 0.8, store.power = 2.0, store.efficiency = 0.81, store.initial_charge = 0.3;
  scenario.drives.storage = store;
  scenario.objective.peak_weight = 0.05;
  const transcription::CollocationProblem problem(scenario);
  const nlp::ScaledProblem scaled(problem, problem.scaling());
  std::vector<double> x(scaled.num_variables());
  scaled.InitialPoint(x.data());
  const transcription::StorageLayout& layout = *problem.storage();
  for (int k = 0; k < layout.intervals(); ++k) {
    x[layout.charge(k)] = 0.3 + 0.01 * k;  // scaled units
    x[layout.discharge(k)] = 0.2 - 0.005 * k;
  }
  std::vector<double> jacobian(scaled.JacobianPattern().size());
  scaled.JacobianValues(x.data(), jacobian.data());
  double worst = 0.0;
  // The store's variables, and every node's time (the store's rows hold t at interval ends).
  std::vector<int> columns;
  for (int i = layout.begin(); i < layout.end(); ++i) columns.push_back(i);
  const transcription::VariableLayout& spatial = problem.layout();
  for (int node = 0; node < spatial.num_nodes(); ++node)
    columns.push_back(spatial.state(node, model::kTime));
  for (int i : columns) worst = std::max(worst, ColumnError(scaled, x, jacobian, i));
  EXPECT_LT(worst, 1e-6);
}

TEST(ScaledProblem, IteratesMapBackAndForthExactly) {
  const Scenario scenario = Small(PaperScenario(kSpatialPhases));
  const transcription::CollocationProblem problem(scenario);
  const nlp::ScaledProblem scaled(problem, problem.scaling());
  NlpIterate iterate;
  for (int i = 0; i < problem.num_variables(); ++i) {
    iterate.x.push_back(std::cos(i));
    iterate.bound_multipliers_lower.push_back(1.0 + i);
    iterate.bound_multipliers_upper.push_back(2.0 + i);
  }
  for (int j = 0; j < problem.num_constraints(); ++j) iterate.constraint_multipliers.push_back(j);
  const NlpIterate back = scaled.FromScaled(scaled.ToScaled(iterate));
  for (int i = 0; i < problem.num_variables(); ++i) {
    EXPECT_NEAR(back.x[i], iterate.x[i], 1e-15 * (1 + std::fabs(iterate.x[i])));
    EXPECT_NEAR(back.bound_multipliers_lower[i], iterate.bound_multipliers_lower[i], 1e-12 * (1 + i));
    EXPECT_NEAR(back.bound_multipliers_upper[i], iterate.bound_multipliers_upper[i], 1e-12 * (2 + i));
  }
  for (int j = 0; j < problem.num_constraints(); ++j)
    EXPECT_NEAR(back.constraint_multipliers[j], j, 1e-12 * (1 + j));
  const NlpIterate primal_only = scaled.ToScaled(NlpIterate{iterate.x, {}, {}, {}});
  EXPECT_TRUE(primal_only.bound_multipliers_lower.empty());
  EXPECT_TRUE(primal_only.constraint_multipliers.empty());
}

TEST(Scaling, TheSolverSeesThePaperInMillimetresAndGramsAsInMetresAndKilograms) {
  ExpectSameScaledProblem(Small(PaperScenario(kSpatialPhases)), Small(Restated(PaperScenario(kSpatialPhases), 1e-3, 1e-3, 1)));
}

TEST(Scaling, ALoadingMoveWithAContainerInMillimetresIsTheSameProblem) {
  // Through the solver's frame: the footprint and the mirror image, both made from lengths.
  Scenario s = PaperScenario(kSpatialPhases);
  s.container = Container{0.1, 0.1};
  s.start.x = 1.0, s.end.x = 0.0;
  for (Stack& stack : s.stacks) stack = {1.0 - stack.to, 1.0 - stack.from, stack.height};
  std::reverse(s.stacks.begin(), s.stacks.end());
  const transcription::SolverFrame metres(Small(s)), millimetres(Small(Restated(s, 1e-3, 1, 1)));
  // The 0.30 stack at the start, [0.9, 1], seen by the box's bottom from 0.95 on, mirrored.
  ASSERT_TRUE(metres.mirrored());
  ASSERT_NEAR(metres.scenario().stacks.front().to, -0.95, 1e-12);
  ExpectSameScaledProblem(metres.scenario(), millimetres.scenario());
}

TEST(Scaling, TheSolverSeesThePaperInMinutesAsInSeconds) {
  ExpectSameScaledProblem(Small(PaperScenario(kSpatialPhases)), Small(Restated(PaperScenario(kSpatialPhases), 1, 1, 60)));
}

TEST(Scaling, DriveLimitsAreTheSameToTheSolverInEveryUnit) {
  const Scenario limited = Small(DriveLimited(PaperScenario(kSpatialPhases)));
  // The limits must be there: each adds rows (and the hoist's bounds).
  EXPECT_GT(transcription::CollocationProblem(limited).num_constraints(),
            transcription::CollocationProblem(Small(PaperScenario(kSpatialPhases))).num_constraints());
  ExpectSameScaledProblem(limited, Restated(limited, 1e-3, 1e-3, 1));
  ExpectSameScaledProblem(limited, Restated(limited, 1, 1, 60));
  ExpectSameScaledProblem(limited, Restated(limited, 0.02, 1e3, 7));
}

// Every dimensional field of the drive model (issue 12), and a peak variable.
TEST(Scaling, DriveLossesAndThePeakAreTheSameToTheSolverInEveryUnit) {
  Scenario lossy = WithLossyDrives(Small(DriveLimited(PaperScenario(kSpatialPhases))), 0.9, 4e-3,
                                   {0.05, 0.1, 0.02}, 0.2, 0.05);
  lossy.limits.grid_power = 0.9;
  lossy.objective.peak_weight = 0.05;
  ASSERT_TRUE(lossy.IsValid(nullptr));
  ASSERT_GE(transcription::CollocationProblem(lossy).peak_variable(), 0);
  ExpectSameScaledProblem(lossy, Restated(lossy, 1e-3, 1e-3, 1));
  ExpectSameScaledProblem(lossy, Restated(lossy, 1, 1, 60));
  ExpectSameScaledProblem(lossy, Restated(lossy, 0.02, 1e3, 7));
}

// The DC-bus store's rows and variables (every one of its fields dimensional), with a grid
// limit and a peak variable beside it, in the time phases too.
TEST(Scaling, TheDcBusStoreIsTheSameToTheSolverInEveryUnit) {
  for (const char* phases : {kSpatialPhases, kTimedEndsPhases}) {
    Scenario stored = Small(DriveLimited(PaperScenario(phases)));
    DcBusStorage store;
    store.capacity = 0.8, store.power = 2.0, store.efficiency = 0.9, store.initial_charge = 0.3;
    store.final_charge = 0.4;
    stored.drives.storage = store;
    stored.objective.peak_weight = 0.05;
    ASSERT_TRUE(stored.IsValid(nullptr)) << phases;
    const transcription::CollocationProblem problem(stored);
    ASSERT_NE(problem.storage(), nullptr);
    EXPECT_GT(problem.num_constraints(),
              transcription::CollocationProblem(Small(DriveLimited(PaperScenario(phases))))
                  .num_constraints());
    ExpectSameScaledProblem(stored, Restated(stored, 1e-3, 1e-3, 1));
    ExpectSameScaledProblem(stored, Restated(stored, 1, 1, 60));
    ExpectSameScaledProblem(stored, Restated(stored, 0.02, 1e3, 7));
  }
}

}  // namespace
}  // namespace stsopt
