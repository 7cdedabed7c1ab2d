// Exact derivatives against central finite differences: the point functions that wrap the model,
// and the assembled collocation NLP (constraint Jacobian, Lagrangian Hessian, objective gradient)
// over the full dense matrices, so that a missing sparsity entry shows up as well as a wrong value.
#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "model/crane_model.h"
#include "stsopt/scenario.h"
#include "lossy_drives.h"
#include "transcription/collocation_problem.h"
#include "transcription/model_functions.h"
#include "transcription/point_function.h"

namespace stsopt {
namespace {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;

constexpr double kStep = 1e-6;       // central differences: truncation ~1e-12, round-off ~1e-10
constexpr double kTolerance = 1e-5;  // |analytic - fd| <= kTolerance * (1 + |fd|)

bool Close(double analytic, double fd) {
  return std::abs(analytic - fd) <= kTolerance * (1.0 + std::abs(fd));
}

// ---------------------------------------------------------------------------------------------
// Point-function level.

using transcription::DrivePowersFunction;
using transcription::LeftSideFunction;
using transcription::PowersFunction;
using transcription::RightSideFunction;

// A generic input: rope kept away from zero (the sway equation divides by it).
std::vector<double> RandomInput(int size, std::mt19937* random) {
  std::uniform_real_distribution<double> draw(-1.0, 1.0);
  std::vector<double> input(size);
  for (double& v : input) v = draw(*random);
  if (size < kNumSpatialStates + kNumInputs) return input;  // [speed, ds/dx]: any values
  input[model::kSpatialRope] = 0.45 + 0.25 * draw(*random);
  input[model::kSpatialSway] *= 0.3;
  input[kNumSpatialStates + model::kHoistForce] = 6.0 + 2.0 * draw(*random);
  return input;
}

void CheckPointFunction(const transcription::PointFunction& function, unsigned seed) {
  const int n = function.num_inputs(), m = function.num_outputs();
  const std::set<std::pair<int, int>> jacobian_nonzeros(function.jacobian_nonzeros().begin(),
                                                         function.jacobian_nonzeros().end());
  const std::set<std::pair<int, int>> hessian_nonzeros(function.hessian_nonzeros().begin(),
                                                        function.hessian_nonzeros().end());
  ASSERT_EQ(jacobian_nonzeros.size(), function.jacobian_nonzeros().size()) << "duplicates";
  ASSERT_EQ(hessian_nonzeros.size(), function.hessian_nonzeros().size()) << "duplicates";
  for (const auto& [o, i] : jacobian_nonzeros) {
    ASSERT_TRUE(o >= 0 && o < m && i >= 0 && i < n) << o << ", " << i;
  }
  for (const auto& [i, j] : hessian_nonzeros) {
    ASSERT_TRUE(i >= j && j >= 0 && i < n) << "not lower triangle: " << i << ", " << j;
  }

  std::mt19937 random(seed);
  std::uniform_real_distribution<double> draw(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    const std::vector<double> input = RandomInput(n, &random);
    std::vector<double> weights(m);
    for (double& w : weights) w = draw(random);

    // Value and Jacobian agree at the point itself.
    std::vector<double> value(m), output(m), jacobian(m * n);
    function.Value(input.data(), value.data());
    function.Jacobian(input.data(), output.data(), jacobian.data());
    for (int o = 0; o < m; ++o) EXPECT_DOUBLE_EQ(output[o], value[o]) << "output " << o;

    // Jacobian against differences of Value.
    for (int i = 0; i < n; ++i) {
      std::vector<double> plus = input, minus = input, f_plus(m), f_minus(m);
      plus[i] += kStep;
      minus[i] -= kStep;
      function.Value(plus.data(), f_plus.data());
      function.Value(minus.data(), f_minus.data());
      for (int o = 0; o < m; ++o) {
        const double fd = (f_plus[o] - f_minus[o]) / (2.0 * kStep);
        EXPECT_TRUE(Close(jacobian[o * n + i], fd))
            << "d output " << o << " / d input " << i << ": " << jacobian[o * n + i] << " vs "
            << fd;
        if (std::abs(fd) > 1e-7) {
          EXPECT_TRUE(jacobian_nonzeros.count({o, i})) << "probe missed (" << o << ", " << i << ")";
        }
      }
    }

    // Hessian of sum_o w_o f_o against differences of the gradient w^T J.
    std::vector<double> hessian(n * n, 0.0);
    function.Hessian(input.data(), weights.data(), hessian.data());
    std::vector<double> dense(n * n, 0.0);
    for (const auto& [i, j] : hessian_nonzeros) {
      dense[i * n + j] = hessian[i * n + j];
      dense[j * n + i] = hessian[i * n + j];
    }
    auto gradient = [&](const std::vector<double>& at) {
      std::vector<double> out(m), jac(m * n), g(n, 0.0);
      function.Jacobian(at.data(), out.data(), jac.data());
      for (int o = 0; o < m; ++o)
        for (int i = 0; i < n; ++i) g[i] += weights[o] * jac[o * n + i];
      return g;
    };
    for (int j = 0; j < n; ++j) {
      std::vector<double> plus = input, minus = input;
      plus[j] += kStep;
      minus[j] -= kStep;
      const std::vector<double> g_plus = gradient(plus), g_minus = gradient(minus);
      for (int i = 0; i < n; ++i) {
        const double fd = (g_plus[i] - g_minus[i]) / (2.0 * kStep);
        EXPECT_TRUE(Close(dense[i * n + j], fd))
            << "d2 / d" << i << " d" << j << ": " << dense[i * n + j] << " vs " << fd;
        if (std::abs(fd) > 1e-6) {
          const std::pair<int, int> lower{std::max(i, j), std::min(i, j)};
          EXPECT_TRUE(hessian_nonzeros.count(lower))
              << "probe missed (" << lower.first << ", " << lower.second << ")";
        }
      }
    }
  }
}

TEST(PointFunctionDerivatives, SpatialRightSide) {
  const auto function = transcription::MakePointFunction(RightSideFunction{PaperScenario(kSpatialPhases).crane});
  // The sway equation couples rope, rates, sway and both forces: the Hessian is not empty.
  EXPECT_FALSE(function->hessian_nonzeros().empty());
  // f_time = 1 is constant: no Jacobian entry in its row.
  for (const auto& [o, i] : function->jacobian_nonzeros()) EXPECT_NE(o, model::kTime) << i;
  CheckPointFunction(*function, 1);
}

TEST(PointFunctionDerivatives, SpatialPowers) {
  const auto function = transcription::MakePointFunction(PowersFunction{});
  EXPECT_FALSE(function->hessian_nonzeros().empty());
  CheckPointFunction(*function, 2);
}

TEST(PointFunctionDerivatives, DrivePowersWithLosses) {
  const Scenario s = WithLossyDrives(PaperScenario(kSpatialPhases), 0.85, 4e-3, {0.05, 0.2, 0.02}, 0.3, 0.0);
  const auto function = transcription::MakePointFunction(DrivePowersFunction{s.crane, s.drives});
  EXPECT_FALSE(function->hessian_nonzeros().empty());
  CheckPointFunction(*function, 5);
}

TEST(PointFunctionDerivatives, TrolleySpeed) {
  const auto function = transcription::MakePointFunction(transcription::TrolleySpeedFunction{});
  // Linear in dx_p, curved in the rope, its rate, the sway and its rate.
  EXPECT_FALSE(function->hessian_nonzeros().empty());
  // The value is the trolley's speed, dx_p - sin(theta) dl - l cos(theta) dtheta.
  const double in[] = {1.3, 0.4, -0.2, 0.07, 0.5};
  double out = 0.0;
  function->Value(in, &out);
  EXPECT_NEAR(out, 1.3 + std::sin(0.07) * 0.2 - 0.4 * std::cos(0.07) * 0.5, 1e-15);
  CheckPointFunction(*function, 6);
}

TEST(PointFunctionDerivatives, SpatialLeftSide) {
  const auto function = transcription::MakePointFunction(LeftSideFunction{});
  EXPECT_EQ(function->hessian_nonzeros().size(), static_cast<size_t>(model::kNumSpatialStates));
  CheckPointFunction(*function, 3);
}

// The hand-written second derivatives are the nested-AutoDiff ones, to round-off, on every
// structural entry.
template <class Functor>
void CheckOwnHessianAgainstAutoDiff(const Functor& functor, unsigned seed) {
  static_assert(transcription::HasOwnHessian<Functor>::value);
  const transcription::AutoDiffPointFunction<Functor> function(functor);
  const int n = Functor::kInputs, m = Functor::kOutputs;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> draw(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> input = RandomInput(n, &random), weights(m);
    for (double& w : weights) w = draw(random);
    std::vector<double> own(n * n, 0.0), autodiff(n * n, 0.0);
    function.Hessian(input.data(), weights.data(), own.data());
    function.AutoDiffHessian(input.data(), weights.data(), autodiff.data());
    for (const auto& [i, j] : function.hessian_nonzeros())
      EXPECT_NEAR(own[i * n + j], autodiff[i * n + j], 1e-13 * (1.0 + std::abs(autodiff[i * n + j])))
          << "trial " << trial << ", d2 / d" << i << " d" << j;
    // Nothing outside the probed structure.
    std::vector<double> lower(n * n, 0.0);
    functor.Hessian(input.data(), weights.data(), lower.data());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (lower[i * n + j] != 0.0) {
          EXPECT_GE(i, j);
          EXPECT_NE(std::find(function.hessian_nonzeros().begin(), function.hessian_nonzeros().end(),
                              std::make_pair(i, j)),
                    function.hessian_nonzeros().end())
              << "entry outside the structure: " << i << ", " << j;
        }
  }
}

TEST(PointFunctionDerivatives, OwnHessiansMatchAutoDiff) {
  CheckOwnHessianAgainstAutoDiff(LeftSideFunction{}, 4);
  CheckOwnHessianAgainstAutoDiff(PowersFunction{}, 5);
}

// ---------------------------------------------------------------------------------------------
// Collocation NLP level.

struct Case {
  int intervals, degree, aux_degree;
  double gamma_trolley, gamma_hoist;
  bool drive_limits = false;  // every limits.*_speed and *_power set, so their rows are there
  bool timed_ends = false;    // "phases": "timed_ends": the time phases' rows too (issue 9)
  bool vertical = false;      // start.lift and end.lower: the vertical phases' rows too
  // Every drive loss, auxiliaries and a peak weight (issue 12): DrivePowersFunction's rows and
  // the peak variable's.
  bool lossy = false;
};

std::ostream& operator<<(std::ostream& os, const Case& c) {
  return os << "N=" << c.intervals << " d=" << c.degree << " q=" << c.aux_degree
            << " gamma=(" << c.gamma_trolley << ", " << c.gamma_hoist << ")"
            << (c.drive_limits ? " drive limits" : "") << (c.timed_ends ? " timed ends" : "")
            << (c.vertical ? " lift and lowering" : "") << (c.lossy ? " lossy drives" : "");
}

class CollocationDerivatives : public testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    Scenario scenario = PaperScenario(kSpatialPhases);
    scenario.discretization = {c.intervals, c.degree, c.aux_degree, kUniformGrid, 0.5, kSpatialPhases};
    if (c.timed_ends) {
      scenario.discretization.phases = kTimedEndsPhases;
      scenario.discretization.time_intervals = 3;
    }
    if (c.vertical) scenario.start.vertical_travel = 0.1, scenario.end.vertical_travel = 0.08;
    scenario.regeneration = {c.gamma_trolley, c.gamma_hoist};
    scenario.alpha = 0.3;
    if (c.drive_limits) {
      Limits& limits = scenario.limits;
      limits.trolley_speed = 0.5, limits.hoist_speed = 0.3;
      limits.trolley_power = 0.4, limits.hoist_power = 0.6, limits.grid_power = 0.7;
    }
    if (c.lossy) {
      scenario = WithLossyDrives(scenario, 0.85, 4e-3, {0.05, 0.2, 0.02}, 0.3, 0.05);
      scenario.objective.peak_weight = 0.1;
    }
    problem_ = std::make_unique<transcription::CollocationProblem>(scenario);
    n_ = problem_->num_variables();
    m_ = problem_->num_constraints();
  }

  // The initial guess with noise on every variable, so that no derivative vanishes by accident.
  // Ropes get less noise and stay in [0.2, 0.7] at the nodes: the last Gauss point lies outside
  // the nodes' hull for d >= 3, where rough node values would interpolate to a rope near zero.
  std::vector<double> RandomPoint(unsigned seed) const {
    std::vector<double> x(n_);
    problem_->InitialPoint(x.data());
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> noise(-0.1, 0.1);
    const transcription::VariableLayout& layout = problem_->layout();
    std::vector<bool> is_rope(n_, false);
    for (int node = 0; node < layout.num_nodes(); ++node)
      is_rope[layout.state(node, model::kSpatialRope)] = true;
    for (const transcription::TimeStages* phase : {problem_->hoist_lift(), problem_->lift_off(),
                                                   problem_->set_down(), problem_->hoist_lower()}) {
      if (phase == nullptr) continue;
      for (int node = 0; node < phase->layout().num_nodes(); ++node)
        is_rope[phase->layout().state(node, model::kSpatialRope)] = true;
    }
    for (int i = 0; i < n_; ++i) {
      if (is_rope[i]) {
        x[i] = std::clamp(x[i] + 0.5 * noise(random), 0.2, 0.7);
      } else {
        x[i] += noise(random) * (1.0 + std::abs(x[i]));
      }
    }
    return x;
  }

  // The model divides by the rope: the point must keep it away from zero where it is used.
  void CheckRopesPositive(const std::vector<double>& x) const {
    for (int k = 0; k < problem_->num_move_intervals(); ++k) {
      for (double tau : problem_->collocation_points()) {
        double state[transcription::kNumTimePhaseStates];
        problem_->MoveStateAt(x.data(), k, tau, state);
        ASSERT_GT(state[model::kSpatialRope], 0.1) << "interval " << k << " tau " << tau;
      }
    }
  }

  std::unique_ptr<transcription::CollocationProblem> problem_;
  int n_ = 0, m_ = 0;
};

TEST_P(CollocationDerivatives, PatternsHaveNoDuplicatesAndStayInRange) {
  const nlp::SparsityPattern& jacobian = problem_->JacobianPattern();
  ASSERT_EQ(jacobian.rows.size(), jacobian.cols.size());
  std::set<std::pair<int, int>> seen;
  for (int k = 0; k < jacobian.size(); ++k) {
    const int r = jacobian.rows[k], c = jacobian.cols[k];
    ASSERT_TRUE(r >= 0 && r < m_ && c >= 0 && c < n_) << r << ", " << c;
    EXPECT_TRUE(seen.insert({r, c}).second) << "duplicate Jacobian entry " << r << ", " << c;
  }
  // Every constraint row depends on something.
  std::set<int> rows(jacobian.rows.begin(), jacobian.rows.end());
  EXPECT_EQ(static_cast<int>(rows.size()), m_);

  const nlp::SparsityPattern& hessian = problem_->HessianPattern();
  ASSERT_EQ(hessian.rows.size(), hessian.cols.size());
  seen.clear();
  for (int k = 0; k < hessian.size(); ++k) {
    const int r = hessian.rows[k], c = hessian.cols[k];
    ASSERT_TRUE(r >= c && c >= 0 && r < n_) << "not in the lower triangle: " << r << ", " << c;
    EXPECT_TRUE(seen.insert({r, c}).second) << "duplicate Hessian entry " << r << ", " << c;
  }
  EXPECT_GT(hessian.size(), 0);
}

TEST_P(CollocationDerivatives, JacobianMatchesFiniteDifferences) {
  const nlp::SparsityPattern& pattern = problem_->JacobianPattern();
  for (unsigned seed : {11u, 12u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    std::vector<double> x = RandomPoint(seed);
    ASSERT_NO_FATAL_FAILURE(CheckRopesPositive(x));

    std::vector<double> values(pattern.size());
    problem_->JacobianValues(x.data(), values.data());
    std::vector<double> analytic(static_cast<size_t>(m_) * n_, 0.0);
    for (int k = 0; k < pattern.size(); ++k)
      analytic[static_cast<size_t>(pattern.rows[k]) * n_ + pattern.cols[k]] += values[k];

    std::vector<double> g_plus(m_), g_minus(m_);
    int failures = 0;
    for (int j = 0; j < n_; ++j) {
      const double saved = x[j];
      x[j] = saved + kStep;
      problem_->Constraints(x.data(), g_plus.data());
      x[j] = saved - kStep;
      problem_->Constraints(x.data(), g_minus.data());
      x[j] = saved;
      for (int i = 0; i < m_; ++i) {
        const double fd = (g_plus[i] - g_minus[i]) / (2.0 * kStep);
        const double a = analytic[static_cast<size_t>(i) * n_ + j];
        if (!Close(a, fd) && ++failures <= 20) {
          ADD_FAILURE() << "dg_" << i << " / dx_" << j << ": analytic " << a << ", fd " << fd;
        }
      }
    }
    EXPECT_EQ(failures, 0);
  }
}

TEST_P(CollocationDerivatives, HessianMatchesFiniteDifferencesOfLagrangianGradient) {
  const nlp::SparsityPattern& jacobian = problem_->JacobianPattern();
  const nlp::SparsityPattern& pattern = problem_->HessianPattern();
  for (unsigned seed : {21u, 22u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    std::vector<double> x = RandomPoint(seed);
    ASSERT_NO_FATAL_FAILURE(CheckRopesPositive(x));
    std::mt19937 random(seed + 1000);
    std::uniform_real_distribution<double> draw(-1.0, 1.0);
    std::vector<double> multipliers(m_);
    for (double& v : multipliers) v = draw(random);
    const double objective_factor = 0.5 + 0.5 * draw(random);

    std::vector<double> values(pattern.size());
    problem_->HessianValues(x.data(), objective_factor, multipliers.data(), values.data());
    std::vector<double> analytic(static_cast<size_t>(n_) * n_, 0.0);
    for (int k = 0; k < pattern.size(); ++k) {
      const int r = pattern.rows[k], c = pattern.cols[k];
      analytic[static_cast<size_t>(r) * n_ + c] += values[k];
      if (r != c) analytic[static_cast<size_t>(c) * n_ + r] += values[k];
    }

    // Gradient of the Lagrangian sigma f + lambda^T g, from the (already checked) Jacobian.
    std::vector<double> jacobian_values(jacobian.size()), objective_gradient(n_);
    auto lagrangian_gradient = [&](const std::vector<double>& at) {
      problem_->ObjectiveGradient(at.data(), objective_gradient.data());
      problem_->JacobianValues(at.data(), jacobian_values.data());
      std::vector<double> g(n_);
      for (int i = 0; i < n_; ++i) g[i] = objective_factor * objective_gradient[i];
      for (int k = 0; k < jacobian.size(); ++k)
        g[jacobian.cols[k]] += multipliers[jacobian.rows[k]] * jacobian_values[k];
      return g;
    };

    std::vector<double> fd(static_cast<size_t>(n_) * n_);
    for (int j = 0; j < n_; ++j) {
      const double saved = x[j];
      x[j] = saved + kStep;
      const std::vector<double> plus = lagrangian_gradient(x);
      x[j] = saved - kStep;
      const std::vector<double> minus = lagrangian_gradient(x);
      x[j] = saved;
      for (int i = 0; i < n_; ++i)
        fd[static_cast<size_t>(i) * n_ + j] = (plus[i] - minus[i]) / (2.0 * kStep);
    }

    int failures = 0;
    double largest = 0.0;
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) {
        const double b = fd[static_cast<size_t>(i) * n_ + j];
        const double a = analytic[static_cast<size_t>(i) * n_ + j];
        largest = std::max(largest, std::abs(b));
        if (!Close(a, b) && ++failures <= 20) {
          ADD_FAILURE() << "d2L / dx_" << i << " dx_" << j << ": analytic " << a << ", fd " << b;
        }
        // The true Hessian is symmetric; the differences of the gradient must be too.
        const double b_transposed = fd[static_cast<size_t>(j) * n_ + i];
        if (!Close(b, b_transposed) && ++failures <= 20) {
          ADD_FAILURE() << "fd Hessian not symmetric at " << i << ", " << j << ": " << b << " vs "
                        << b_transposed;
        }
      }
    }
    EXPECT_EQ(failures, 0);
    EXPECT_GT(largest, 1e-3) << "the check would pass for any Hessian";
  }
}

TEST_P(CollocationDerivatives, ObjectiveGradientMatchesFiniteDifferences) {
  std::vector<double> x = RandomPoint(31);
  std::vector<double> gradient(n_);
  problem_->ObjectiveGradient(x.data(), gradient.data());
  double total = 0.0;
  for (int j = 0; j < n_; ++j) {
    const double saved = x[j];
    x[j] = saved + kStep;
    const double plus = problem_->Objective(x.data());
    x[j] = saved - kStep;
    const double minus = problem_->Objective(x.data());
    x[j] = saved;
    const double fd = (plus - minus) / (2.0 * kStep);
    EXPECT_TRUE(Close(gradient[j], fd)) << "df / dx_" << j << ": " << gradient[j] << " vs " << fd;
    total += std::abs(gradient[j]);
  }
  // alpha on the final time and 1 - alpha on each final energy; with the lossy drives also
  // 1 - alpha times the 0.05 W of auxiliaries on the time and the peak weight 0.1 on the peak.
  const double lossy = GetParam().lossy ? 0.7 * 0.05 + 0.7 * 0.1 : 0.0;
  EXPECT_NEAR(total, 0.3 + 2.0 * 0.7 + lossy, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    SmallGrids, CollocationDerivatives,
    testing::Values(Case{4, 1, 1, 0.8, 0.8}, Case{4, 1, 0, 0.8, 0.8}, Case{4, 2, 1, 0.8, 0.8},
                    Case{4, 3, 2, 0.8, 0.8}, Case{6, 2, 2, 0.8, 0.8}, Case{6, 3, 0, 0.8, 0.8},
                    Case{4, 2, 1, 1.0, 1.0}, Case{4, 2, 1, 0.0, 0.0}, Case{6, 1, 2, 1.0, 0.0},
                    Case{4, 1, 1, 0.8, 0.8, true}, Case{4, 3, 2, 0.8, 0.8, true},
                    Case{6, 1, 1, 0.8, 0.8, false, true}, Case{6, 2, 0, 0.8, 0.8, false, true},
                    Case{6, 3, 2, 0.8, 0.8, true, true},
                    Case{6, 1, 1, 0.8, 0.8, false, true, true},
                    Case{6, 3, 2, 0.8, 0.8, true, true, true},
                    Case{4, 2, 1, 0.8, 0.6, true, false, false, true},
                    Case{6, 1, 1, 0.7, 0.0, true, true, true, true}));

}  // namespace
}  // namespace stsopt
