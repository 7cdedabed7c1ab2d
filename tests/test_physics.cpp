// Physics checks: the drive powers are the rate of change of the mechanical energy along a
// simulated motion, the spatial model is the time model divided by the speed, and an optimal
// solve with full regeneration spends exactly the change of mechanical energy (up to the
// discretization error), and so does its time-domain replay (up to the quadrature error).
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "model/crane_model.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {
namespace {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;
using model::kNumTimeStates;

using TimeState = std::vector<double>;
using InputSignal = std::function<void(double t, double* u)>;

// A state with the redundant coordinates consistent: the payload hangs at y_p = l cos(theta)
// below the rail, moving with dy_p = d/dt (l cos(theta)). The energy balance holds only there.
TimeState ConsistentState(double speed, double rope, double rope_rate, double sway,
                          double sway_rate) {
  TimeState x(kNumTimeStates);
  x[model::kPosition] = 0.2;
  x[model::kSpeed] = speed;
  x[model::kRope] = rope;
  x[model::kRopeRate] = rope_rate;
  x[model::kSway] = sway;
  x[model::kSwayRate] = sway_rate;
  x[model::kDepth] = rope * std::cos(sway);
  x[model::kDepthRate] = rope_rate * std::cos(sway) - rope * sway_rate * std::sin(sway);
  return x;
}

TimeState Derivative(const CraneParameters& crane, const TimeState& x, const double* u) {
  TimeState dxdt(kNumTimeStates);
  model::TimeDynamics(crane, x.data(), u, dxdt.data());
  return dxdt;
}

// Classical fixed-step RK4; returns the state at every step, t_k = k * step.
std::vector<TimeState> Simulate(const CraneParameters& crane, TimeState x,
                                const InputSignal& input, double step, int steps) {
  auto add = [](const TimeState& a, const TimeState& b, double scale) {
    TimeState c(a.size());
    for (size_t i = 0; i < a.size(); ++i) c[i] = a[i] + scale * b[i];
    return c;
  };
  std::vector<TimeState> trajectory{x};
  double u[kNumInputs];
  for (int k = 0; k < steps; ++k) {
    const double t = k * step;
    input(t, u);
    const TimeState k1 = Derivative(crane, x, u);
    input(t + 0.5 * step, u);
    const TimeState k2 = Derivative(crane, add(x, k1, 0.5 * step), u);
    const TimeState k3 = Derivative(crane, add(x, k2, 0.5 * step), u);
    input(t + step, u);
    const TimeState k4 = Derivative(crane, add(x, k3, step), u);
    for (int i = 0; i < kNumTimeStates; ++i)
      x[i] += step / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    trajectory.push_back(x);
  }
  return trajectory;
}

double TotalPower(const TimeState& x, const double* u) {
  return model::TrolleyPower(x[model::kSpeed], x[model::kRope], x[model::kRopeRate],
                             x[model::kSway], x[model::kSwayRate], u[model::kTrolleyForce]) +
         model::HoistPower(x[model::kRopeRate], u[model::kHoistForce]);
}

class SimulatedMotion : public testing::Test {
 protected:
  static constexpr double kStep = 1e-4;
  static constexpr int kSteps = 20000;  // 2 s

  void SetUp() override {
    crane_ = PaperScenario(kSpatialPhases).crane;
    const double weight = crane_.payload_mass * crane_.gravity;
    // Time-varying inputs around holding the payload, from a moving, swinging, hoisting state.
    input_ = [weight](double t, double* u) {
      u[model::kTrolleyForce] = 0.5 * std::sin(3.0 * t);
      u[model::kHoistForce] = weight + 0.3 * std::cos(2.0 * t);
    };
    trajectory_ = Simulate(crane_, ConsistentState(0.3, 0.4, 0.1, 0.05, 0.4), input_, kStep,
                           kSteps);
    energy_.resize(trajectory_.size());
    power_.resize(trajectory_.size());
    for (size_t k = 0; k < trajectory_.size(); ++k) {
      energy_[k] = model::MechanicalEnergy(crane_, trajectory_[k].data());
      double u[kNumInputs];
      input_(k * kStep, u);
      power_[k] = TotalPower(trajectory_[k], u);
    }
    power_scale_ = 0.0;
    for (double p : power_) power_scale_ = std::max(power_scale_, std::abs(p));
  }

  CraneParameters crane_;
  InputSignal input_;
  std::vector<TimeState> trajectory_;
  std::vector<double> energy_, power_;
  double power_scale_ = 0.0;
};

TEST_F(SimulatedMotion, TheMotionIsNotTrivial) {
  // Otherwise the balance below would hold for any power formula.
  EXPECT_GT(power_scale_, 0.05);
  double sway_max = 0.0, rope_min = 1e9, rope_max = 0.0;
  for (const TimeState& x : trajectory_) {
    sway_max = std::max(sway_max, std::abs(x[model::kSway]));
    rope_min = std::min(rope_min, x[model::kRope]);
    rope_max = std::max(rope_max, x[model::kRope]);
  }
  EXPECT_GT(sway_max, 0.05);
  EXPECT_GT(rope_max - rope_min, 0.02);
  EXPECT_GT(rope_min, 0.1);  // the pendulum stays a pendulum
}

TEST_F(SimulatedMotion, DepthStaysRopeTimesCosineOfSway) {
  // The time model carries y_p besides l and theta; its accelerations must keep them consistent.
  for (size_t k = 0; k < trajectory_.size(); k += 500) {
    const TimeState& x = trajectory_[k];
    EXPECT_NEAR(x[model::kDepth], x[model::kRope] * std::cos(x[model::kSway]), 1e-9) << k;
    EXPECT_NEAR(x[model::kDepthRate],
                x[model::kRopeRate] * std::cos(x[model::kSway]) -
                    x[model::kRope] * x[model::kSwayRate] * std::sin(x[model::kSway]),
                1e-9)
        << k;
  }
}

TEST_F(SimulatedMotion, PowersAreTheRateOfChangeOfMechanicalEnergy) {
  int samples = 0;
  for (int k = 100; k < kSteps; k += 97) {
    const double rate = (energy_[k + 1] - energy_[k - 1]) / (2.0 * kStep);
    EXPECT_NEAR(rate, power_[k], 1e-6 * power_scale_) << "t = " << k * kStep;
    ++samples;
  }
  EXPECT_GT(samples, 100);
}

TEST_F(SimulatedMotion, WorkOfTheDrivesIsTheChangeOfMechanicalEnergy) {
  double work = 0.0, absolute_work = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    work += 0.5 * kStep * (power_[k] + power_[k + 1]);
    absolute_work += 0.5 * kStep * (std::abs(power_[k]) + std::abs(power_[k + 1]));
  }
  const double change = energy_.back() - energy_.front();
  EXPECT_NEAR(work, change, 1e-6 * absolute_work);
  EXPECT_GT(std::abs(change), 1e-3);
}

// ---------------------------------------------------------------------------------------------
TEST(SpatialModel, IsTheTimeModelDividedBySpeed) {
  const CraneParameters crane = PaperScenario(kSpatialPhases).crane;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> draw(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double speed = 0.05 + 0.5 * (1.0 + draw(random));
    const TimeState x = ConsistentState(speed, 0.45 + 0.25 * draw(random), 0.3 * draw(random),
                                        0.1 * draw(random), 0.5 * draw(random));
    const double u[kNumInputs] = {draw(random), 5.9 + 2.0 * draw(random)};
    const double z[kNumDrives] = {draw(random), draw(random)};

    double s[kNumSpatialStates];
    s[model::kTime] = 1.3;
    for (int i = model::kSpeed; i < kNumTimeStates; ++i) s[i] = x[i];  // same indices 1..7
    s[model::kTrolleyEnergy] = 0.2;
    s[model::kHoistEnergy] = -0.1;
    static_assert(static_cast<int>(model::kSpeed) == static_cast<int>(model::kSpatialSpeed) &&
                      static_cast<int>(model::kSwayRate) ==
                          static_cast<int>(model::kSpatialSwayRate),
                  "the test relies on the shared indices 1..7");

    const TimeState dxdt = Derivative(crane, x, u);
    double f[kNumSpatialStates];
    model::SpatialRightSide(crane, s, u, z, f);
    // dx/dx_p = (dx/dt) / (dx_p/dt); dt/dx_p = 1 / speed; dE/dx_p = z / speed.
    double ds_dx[kNumSpatialStates];
    ds_dx[model::kTime] = 1.0 / speed;
    for (int i = model::kSpeed; i < kNumTimeStates; ++i) ds_dx[i] = dxdt[i] / speed;
    ds_dx[model::kTrolleyEnergy] = z[model::kTrolleyDrive] / speed;
    ds_dx[model::kHoistEnergy] = z[model::kHoistDrive] / speed;
    for (int i = 0; i < kNumSpatialStates; ++i)
      EXPECT_NEAR(f[i] / speed, ds_dx[i], 1e-12 * (1.0 + std::abs(ds_dx[i]))) << "component " << i;

    // The implicit form speed * s' = f holds exactly for that slope.
    double left[kNumSpatialStates];
    model::SpatialLeftSide(speed, ds_dx, left);
    for (int i = 0; i < kNumSpatialStates; ++i)
      EXPECT_NEAR(left[i], f[i], 1e-12 * (1.0 + std::abs(f[i]))) << "component " << i;

    // The spatial powers are the time model's; their sum is dE_mech/dt along the motion.
    double power[kNumDrives];
    model::SpatialPowers(s, u, power);
    EXPECT_DOUBLE_EQ(power[model::kTrolleyDrive] + power[model::kHoistDrive], TotalPower(x, u));
    const double epsilon = 1e-6;
    TimeState ahead = x, behind = x;
    for (int i = 0; i < kNumTimeStates; ++i) {
      ahead[i] += epsilon * dxdt[i];
      behind[i] -= epsilon * dxdt[i];
    }
    const double rate = (model::MechanicalEnergy(crane, ahead.data()) -
                         model::MechanicalEnergy(crane, behind.data())) /
                        (2.0 * epsilon);
    EXPECT_NEAR(rate, TotalPower(x, u), 1e-7 * (1.0 + std::abs(rate)));
  }
}

// ---------------------------------------------------------------------------------------------
// With gamma = 1 the epigraph max(P, gamma P) is P itself, so the energy the solve reports is the
// work of the drives, which is the change of mechanical energy: zero kinetic at both rests, and
// -m2 g (y_end - y_start) potential. The end is lifted so that this is not zero.
Solution SolveFullRegeneration(int intervals) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.regeneration = {1.0, 1.0};
  scenario.end.depth = 0.25;
  scenario.alpha = 0.5;
  scenario.discretization.intervals = intervals;
  return Solve(scenario, SolveOptions());
}

struct Balance {
  double epigraph, mechanical;
  double error() const { return std::abs(epigraph - mechanical); }
};

Balance EnergyBalance(const Solution& solution) {
  const CraneParameters& crane = solution.scenario.crane;
  auto mechanical = [&](const TrajectoryPoint& p) {
    const double x[kNumTimeStates] = {p.x_p, p.dx_p, p.y_p, p.dy_p, p.l, p.dl, p.theta, p.dtheta};
    return model::MechanicalEnergy(crane, x);
  };
  return {solution.energy_total(),
          mechanical(solution.trajectory.back()) - mechanical(solution.trajectory.front())};
}

TEST(FullRegeneration, EpigraphEnergyIsTheChangeOfMechanicalEnergy) {
  const Solution coarse = SolveFullRegeneration(25);
  const Solution medium = SolveFullRegeneration(50);
  const Solution fine = SolveFullRegeneration(100);
  for (const Solution* s : {&coarse, &medium, &fine}) {
    ASSERT_TRUE(s->summary.converged()) << s->summary.solver_status << ": " << s->summary.message;
    ASSERT_FALSE(s->trajectory.empty());
  }

  const Scenario& scenario = medium.scenario;
  const double lift = -scenario.crane.payload_mass * scenario.crane.gravity *
                      (scenario.end.depth - scenario.start.depth);
  const Balance balance = EnergyBalance(medium);
  // Both ends are at rest: the mechanical change is the potential one.
  EXPECT_NEAR(balance.mechanical, lift, 1e-9);
  EXPECT_GT(balance.mechanical, 0.1);
  EXPECT_NEAR(balance.epigraph, balance.mechanical, 0.03 * balance.mechanical)
      << "E_T + E_H = " << balance.epigraph << ", change of mechanical energy "
      << balance.mechanical;

  // The gap is discretization error: it shrinks as the grid is refined.
  const double coarse_error = EnergyBalance(coarse).error();
  const double fine_error = EnergyBalance(fine).error();
  EXPECT_LT(fine_error, 0.5 * coarse_error)
      << "N = 25: " << coarse_error << ", N = 50: " << balance.error() << ", N = 100: "
      << fine_error;
  EXPECT_LT(fine_error, 0.01 * balance.mechanical);
}

TEST(FullRegeneration, ReplayEnergyIsTheChangeOfTheReplaysMechanicalEnergy) {
  // With gamma = 1 for both drives max(P, gamma P) = P, and P_T + P_H is the rate of change of
  // the mechanical energy, so the replay's energy must be E_mech(replay end) - E_mech(start),
  // whatever the end state the replay drifts to. The end state comes from the verification's
  // end errors; the energy from its Simpson quadrature of the sampled powers.
  const Solution solution = SolveFullRegeneration(50);
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const Verification v = Verify(solution);
  ASSERT_TRUE(v.open_loop.replayed) << v.reason;
  const Scenario& sc = solution.scenario;
  const double start[kNumTimeStates] = {sc.start.x, 0, sc.start.depth, 0, sc.start.depth, 0, 0, 0};
  const double end[kNumTimeStates] = {sc.end.x + v.open_loop.end_position_error,
                                      v.open_loop.end_speed_error,
                                      sc.end.depth + v.open_loop.end_depth_error,
                                      v.open_loop.end_depth_rate_error,
                                      sc.end.depth + v.open_loop.end_rope_error,
                                      v.open_loop.end_rope_rate_error,
                                      v.open_loop.end_sway_error,
                                      v.open_loop.end_sway_rate_error};
  const double change =
      model::MechanicalEnergy(sc.crane, end) - model::MechanicalEnergy(sc.crane, start);
  // The replay's own end, not the plan's: at N = 50 it ends 147 mm too deep and still moving,
  // so its change (-0.565 J) is far from the planned lift (+0.294 J).
  // Tolerance: dopri5 holds each step's error to 1e-10 (absolute and relative) on states of
  // order 1, so a few thousand steps stay well below 1e-7 J, and Simpson's rule on 50 samples
  // of a smooth power per interval is far more accurate still. Measured: 8e-9 J.
  EXPECT_NEAR(v.open_loop.energy, change, 1e-7);
}

}  // namespace
}  // namespace stsopt
