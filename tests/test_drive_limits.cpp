// The drive limits (limits.trolley_speed, hoist_speed, trolley_power, hoist_power, grid_power).
// Each binds: set below the peak of the unlimited optimum, the limited optimum reaches it at the
// constrained points (every interval end and collocation point) and no further, the move costs
// more than without, and between the points the limit holds up to a small measured overshoot.
// The initial guess keeps the limits too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/crane_model.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"
#include "transcription/initial_guess.h"

namespace stsopt {
namespace {

using transcription::CollocationProblem;

enum class Limit { kTrolleySpeed, kHoistSpeed, kTrolleyPower, kHoistPower, kGridPower,
                   kGridDrawn };  // the last not a limit: what the grid power bounds

const char* Name(Limit limit) {
  switch (limit) {
    case Limit::kTrolleySpeed: return "trolley_speed";
    case Limit::kHoistSpeed: return "hoist_speed";
    case Limit::kTrolleyPower: return "trolley_power";
    case Limit::kHoistPower: return "hoist_power";
    case Limit::kGridPower: return "grid_power";
    case Limit::kGridDrawn: return "P_grid";
  }
  return "";
}

std::optional<double>& Field(Limits& limits, Limit limit) {
  switch (limit) {
    case Limit::kTrolleySpeed: return limits.trolley_speed;
    case Limit::kHoistSpeed: return limits.hoist_speed;
    case Limit::kTrolleyPower: return limits.trolley_power;
    case Limit::kHoistPower: return limits.hoist_power;
    case Limit::kGridPower:
    case Limit::kGridDrawn: break;
  }
  return limits.grid_power;
}

// The limited quantity at unit coordinate tau of `interval`, recomputed from the solution's
// state polynomial, inputs and epigraph polynomial: |dx_T/dt|, |dl|, |P_T|, |P_H|, z_T + z_H,
// max(P_T, gamma_T P_T) + max(P_H, gamma_H P_H).
double Quantity(const CollocationProblem& problem, const Regeneration& gamma, const double* x,
                int interval, double tau, Limit limit) {
  double s[model::kNumSpatialStates], u[model::kNumInputs], z[model::kNumDrives];
  double power[model::kNumDrives];
  problem.StateAt(x, interval, tau, s);
  problem.InputsOf(x, interval, u);
  problem.AuxAt(x, interval, tau, z);
  model::SpatialPowers(s, u, power);
  switch (limit) {
    case Limit::kTrolleySpeed:
      return std::fabs(s[model::kSpatialSpeed] - std::sin(s[model::kSpatialSway]) *
                                                     s[model::kSpatialRopeRate] -
                       s[model::kSpatialRope] * std::cos(s[model::kSpatialSway]) *
                           s[model::kSpatialSwayRate]);
    case Limit::kHoistSpeed: return std::fabs(s[model::kSpatialRopeRate]);
    case Limit::kTrolleyPower: return std::fabs(power[model::kTrolleyDrive]);
    case Limit::kHoistPower: return std::fabs(power[model::kHoistDrive]);
    case Limit::kGridPower: return z[model::kTrolleyDrive] + z[model::kHoistDrive];
    case Limit::kGridDrawn: {
      return model::SuppliedPower(power[model::kTrolleyDrive], gamma.trolley) +
             model::SuppliedPower(power[model::kHoistDrive], gamma.hoist);
    }
  }
  return 0.0;
}

struct Peaks {
  double at_points = 0.0;  // over tau = 0, the collocation points and 1 of every interval
  double between = 0.0;    // over 65 points per interval, ends included
};

Peaks PeaksOf(const Solution& solution, Limit limit) {
  const CollocationProblem problem(solution.scenario);
  const double* x = solution.iterate.x.data();
  const Regeneration& gamma = solution.scenario.regeneration;
  Peaks peaks;
  for (int k = 0; k < problem.layout().intervals(); ++k) {
    std::vector<double> points{0.0, 1.0};
    for (double tau : problem.collocation_points()) points.push_back(tau);
    for (double tau : points)
      peaks.at_points = std::max(peaks.at_points, Quantity(problem, gamma, x, k, tau, limit));
    for (int j = 0; j <= 64; ++j)
      peaks.between = std::max(peaks.between, Quantity(problem, gamma, x, k, j / 64.0, limit));
  }
  return peaks;
}

Scenario Paper() {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 40;  // small, so that each solve takes about a second
  return scenario;
}

class DriveLimits : public ::testing::TestWithParam<Limit> {
 protected:
  static void SetUpTestSuite() { unlimited_ = new Solution(Solve(Paper(), SolveOptions{})); }
  static void TearDownTestSuite() { delete unlimited_; }
  static Solution* unlimited_;
};
Solution* DriveLimits::unlimited_ = nullptr;

// Between the points, relative to the limit. Measured on this grid (N 40, d 1): at most 1.1e-8
// over (the trolley speed; |dl| and z_T + z_H are linear between the nodes and cannot exceed).
constexpr double kBetweenTolerance = 1e-6;

TEST_P(DriveLimits, BindsAtThePointsAndHoldsBetweenThem) {
  const Limit limit = GetParam();
  ASSERT_TRUE(unlimited_->summary.converged()) << unlimited_->summary.FullReport();
  // For the grid: what the drives draw. The optimum's z need not be unique (a linear z over
  // three points), so its peak can come down at no cost, what the drives draw cannot.
  const Peaks free = PeaksOf(*unlimited_, limit == Limit::kGridPower ? Limit::kGridDrawn : limit);
  ASSERT_GT(free.at_points, 0.0) << Name(limit);

  Scenario scenario = Paper();
  const double bound = 0.8 * free.at_points;
  Field(scenario.limits, limit) = bound;
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;
  const Solution limited = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(limited.summary.converged()) << Name(limit) << ": " << limited.summary.FullReport();

  const Peaks peaks = PeaksOf(limited, limit);
  EXPECT_NEAR(peaks.at_points, bound, 1e-6 * bound) << Name(limit);
  EXPECT_LE(peaks.between, bound * (1.0 + kBetweenTolerance)) << Name(limit);
  // Costlier than without: the unlimited optimum is not feasible any more. The problem has
  // local minima (at N 40 the cold unlimited solve ends 3e-5 above the one reached from the
  // grid-limited solution), so "without" is the better of the cold solve and the one started
  // from the limited solution, which the limit-free problem can only improve on.
  const NlpIterate primal{limited.iterate.x, {}, {}, {}};  // the limits' rows have multipliers
  const Solution released = Solve(Paper(), SolveOptions{}, &primal);
  ASSERT_TRUE(released.summary.converged()) << released.summary.FullReport();
  const double best_free = std::min(unlimited_->summary.objective, released.summary.objective);
  EXPECT_GT(limited.summary.objective, best_free * (1.0 + 1e-6)) << Name(limit);
  // And a slower trolley makes a slower move.
  if (limit == Limit::kTrolleySpeed) EXPECT_GT(limited.final_time, unlimited_->final_time * 1.01);
}

INSTANTIATE_TEST_SUITE_P(EachLimit, DriveLimits,
                         testing::Values(Limit::kTrolleySpeed, Limit::kHoistSpeed,
                                         Limit::kTrolleyPower, Limit::kHoistPower,
                                         Limit::kGridPower),
                         [](const testing::TestParamInfo<Limit>& info) {
                           return std::string(Name(info.param));
                         });

TEST(DriveLimits, TheGridPowerBoundsWhatBothDrivesDrawTogether) {
  // P_grid = max(P_T, gamma_T P_T) + max(P_H, gamma_H P_H) <= z_T + z_H <= grid_power at every
  // trajectory point: the bound on the epigraph variables is a safe bound on the grid's power.
  Scenario scenario = Paper();
  scenario.limits.grid_power = 0.5;
  const Solution solution = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  double peak = 0.0;
  for (const TrajectoryPoint& p : solution.trajectory) {
    const double drawn = std::max(p.P_T, scenario.regeneration.trolley * p.P_T) +
                         std::max(p.P_H, scenario.regeneration.hoist * p.P_H);
    EXPECT_NEAR(p.P_grid, drawn, 1e-12 * (1.0 + std::fabs(drawn)));
    EXPECT_LE(p.P_grid, p.z_T + p.z_H + 1e-7);  // to the solver's tolerance on z >= P
    peak = std::max(peak, p.P_grid);
  }
  EXPECT_LE(peak, 0.5 * (1.0 + 1e-6));
  EXPECT_GT(peak, 0.45);  // it binds, near enough: the epigraph is tight where it matters
}

TEST(DriveLimits, TheTrajectoryReportsTheTrolleySpeed) {
  Scenario scenario = Paper();
  scenario.discretization.intervals = 10;
  const Solution solution = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  for (const TrajectoryPoint& p : solution.trajectory) {
    const double speed = p.dx_p - std::sin(p.theta) * p.dl - p.l * std::cos(p.theta) * p.dtheta;
    EXPECT_NEAR(p.trolley_speed, speed, 1e-12);
    // P_T = F_T dx_T/dt, the paper's trolley power.
    EXPECT_NEAR(p.P_T, p.F_T * speed, 1e-12);
  }
}

struct GuessPeaks {
  double trolley_speed = 0, hoist_speed = 0;
};

GuessPeaks PeaksOf(const transcription::InitialGuess& guess, const Scenario& scenario) {
  GuessPeaks peak;
  for (int i = 0; i <= 5000; ++i) {
    const double x = scenario.start.x + (scenario.end.x - scenario.start.x) * i / 5000.0;
    const transcription::GuessPoint point = guess.At(x);
    const double* s = point.state;
    const double speed = s[model::kSpatialSpeed] -
                         std::sin(s[model::kSpatialSway]) * s[model::kSpatialRopeRate] -
                         s[model::kSpatialRope] * std::cos(s[model::kSpatialSway]) *
                             s[model::kSpatialSwayRate];
    peak.trolley_speed = std::max(peak.trolley_speed, std::fabs(speed));
    peak.hoist_speed = std::max(peak.hoist_speed, std::fabs(s[model::kSpatialRopeRate]));
  }
  return peak;
}

// The guess the solver starts from keeps the speed limits, however tight.
TEST(DriveLimits, TheInitialGuessKeepsTheSpeedLimits) {
  const Scenario free = PaperScenario(kSpatialPhases);
  const transcription::InitialGuess unlimited(free);
  const GuessPeaks before = PeaksOf(unlimited, free);
  for (const auto& [trolley, hoist] : {std::pair{0.3, 0.05}, std::pair{0.05, 0.3},
                                       std::pair{0.3, 1e-3}, std::pair{1e-3, 1e-3}}) {
    Scenario scenario = free;
    scenario.limits.trolley_speed = trolley, scenario.limits.hoist_speed = hoist;
    // Below what the unlimited guess does, so that the guess must change.
    ASSERT_GT(before.trolley_speed, std::min(trolley, hoist));
    ASSERT_GT(before.hoist_speed, hoist);
    const transcription::InitialGuess guess(scenario);
    const GuessPeaks after = PeaksOf(guess, scenario);
    EXPECT_LE(after.trolley_speed, trolley) << trolley << " " << hoist;
    EXPECT_LE(after.hoist_speed, hoist) << trolley << " " << hoist;
    EXPECT_GT(guess.transfer_time(), unlimited.transfer_time()) << trolley << " " << hoist;
    EXPECT_DOUBLE_EQ(transcription::EstimatedTransferTime(scenario), guess.transfer_time());
  }
}

TEST(DriveLimits, PowerLimitsDoNotSlowTheGuess) {
  // Its steep lift overstates the power the optimum needs by far: slowed for it, the guess
  // (and with it the NLP's time scale) would be several times slower than the solution.
  Scenario scenario = PaperScenario(kSpatialPhases);
  const double unlimited = transcription::EstimatedTransferTime(scenario);
  scenario.limits.trolley_power = 1e-3, scenario.limits.hoist_power = 1e-3;
  scenario.limits.grid_power = 1e-3;
  EXPECT_EQ(transcription::EstimatedTransferTime(scenario), unlimited);
}

TEST(DriveLimits, WithoutLimitsTheGuessTakesTheForceLimitedTime) {
  // pi sqrt(L / (2 a)), a = 0.8 min |F_T limit| / (m1 + m2): the paper's time scale, unchanged.
  const Scenario paper = PaperScenario(kSpatialPhases);
  const double a = 0.8 * 1.0 / (1.2 + 0.6);
  EXPECT_NEAR(transcription::EstimatedTransferTime(paper), M_PI * std::sqrt(1.0 / (2.0 * a)),
              1e-12);
}

}  // namespace
}  // namespace stsopt
