// The drive model (issue 12, model/drive_losses.h) against numbers worked out by hand, and its
// bookkeeping: along a replay the grid's energy is the crane's change of mechanical energy
// plus every loss, each integrated on its own; the copper loss is R times the integral of F^2.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "model/crane_model.h"
#include "model/drive_losses.h"
#include "stsopt/scenario.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"
#include "transcription/energy_breakdown.h"
#include "verify/simpson.h"
#include "lossy_drives.h"

namespace stsopt {
namespace {

using model::DriveFlow;

// Paper-sized drives with every loss on.
Scenario Lossy() {
  Scenario s = WithLossyDrives(PaperScenario(kSpatialPhases), 0.85, 4e-3, {0.05, 0.2, 0.02}, 0.3, 0.05);
  s.regeneration = {0.7, 0.6};
  return s;
}

TEST(FrictionForce, IsCoulombPlusViscousSmoothedBelowTheSmoothingSpeed) {
  const DriveFriction friction{2.0, 3.0, 0.01};
  // Far above eps: coulomb + viscous v, to (eps / v)^2 / 2.
  EXPECT_NEAR(model::FrictionForce(friction, 1.0), 2.0 + 3.0, 2.0 * 0.5e-4 + 1e-12);
  // At v = eps: coulomb / sqrt(2) + viscous eps.
  EXPECT_NEAR(model::FrictionForce(friction, 0.01), 2.0 / std::sqrt(2.0) + 0.03, 1e-15);
  EXPECT_EQ(model::FrictionForce(friction, 0.0), 0.0);
  for (double v : {-2.0, -1e-3, 1e-5, 0.7}) {
    EXPECT_DOUBLE_EQ(model::FrictionForce(friction, -v), -model::FrictionForce(friction, v));
    EXPECT_GT(model::FrictionForce(friction, v) * v, 0.0) << "friction always takes power";
  }
}

TEST(DriveFlows, MotorForcesAddInertiaAndFrictionToTheForcesOnTheCrane) {
  const Scenario s = Lossy();
  const double speed = 0.4, rope = 0.5, rope_rate = -0.2, sway = 0.05, sway_rate = -0.1;
  const double ft = 0.6, fh = 6.2;
  DriveFlow<double> flows[model::kNumDrives];
  model::DriveFlows(s.crane, s.drives, speed, rope, rope_rate, sway, sway_rate, ft, fh, flows);
  // Trolley by hand: v = dx_p - sin(th) dl - l cos(th) dth, a = (F_T + F_H sin th) / m1.
  const double v = speed - std::sin(sway) * rope_rate - rope * std::cos(sway) * sway_rate;
  const double a = (ft + fh * std::sin(sway)) / s.crane.trolley_mass;
  const double friction = 0.05 * v / std::sqrt(v * v + 0.02 * 0.02) + 0.2 * v;
  const double motor = ft + 0.3 * a + friction;
  const DriveFlow<double>& trolley = flows[model::kTrolleyDrive];
  EXPECT_NEAR(trolley.motor_force, motor, 1e-14);
  EXPECT_NEAR(trolley.Electrical(), motor * v + 4e-3 * motor * motor, 1e-14);
  EXPECT_NEAR(trolley.mechanical, ft * v, 1e-15);
  // Hoist: the drum hauls in at w = -dl against F_H; its acceleration is -d2l/dt2 of eq. 1.
  double x[model::kNumTimeStates] = {0.0, speed, rope * std::cos(sway), 0.0, rope, rope_rate,
                                     sway, sway_rate};
  const double u[model::kNumInputs] = {ft, fh};
  double dxdt[model::kNumTimeStates];
  model::TimeDynamics(s.crane, x, u, dxdt);
  const double w = -rope_rate, dw = -dxdt[model::kRopeRate];
  const double hoist_motor = fh + 0.3 * dw + 0.05 * w / std::sqrt(w * w + 4e-4) + 0.2 * w;
  const DriveFlow<double>& hoist = flows[model::kHoistDrive];
  EXPECT_NEAR(hoist.motor_force, hoist_motor, 1e-13);
  EXPECT_NEAR(hoist.Electrical(), hoist_motor * w + 4e-3 * hoist_motor * hoist_motor, 1e-13);
  EXPECT_NEAR(hoist.mechanical, model::HoistPower(rope_rate, fh), 1e-15);
}

TEST(SuppliedPower, IsTheMaxOfTheTwoLinearEpigraphBounds) {
  // e / eta_m motoring, eta_r e regenerating; max(e / eta_m, eta_r e) everywhere, which is what
  // the NLP's two rows z >= e / eta_m, z >= eta_r e make z when it is pushed down.
  EXPECT_DOUBLE_EQ(model::SuppliedPower(3.0, 0.6, 0.75), 4.0);
  EXPECT_DOUBLE_EQ(model::SuppliedPower(-3.0, 0.6, 0.75), -1.8);
  for (double e : {-5.0, -0.1, 0.0, 0.2, 7.0})
    EXPECT_DOUBLE_EQ(model::SuppliedPower(e, 0.6, 0.75), std::max(e / 0.75, 0.6 * e));
  // Without a motoring efficiency: the paper's max(P, gamma P).
  EXPECT_DOUBLE_EQ(model::SuppliedPower(3.0, 0.6), 3.0);
}

TEST(PowerBalance, OfLosslessDrivesIsThePapersEnergyModelToTheBit) {
  const Scenario paper = PaperScenario(kSpatialPhases);
  const double speed = 0.3, rope = 0.45, rope_rate = 0.25, sway = -0.04, sway_rate = 0.2;
  for (const std::array<double, 2> f : {std::array<double, 2>{0.7, 6.0}, {-0.9, 5.1}}) {
    const model::PowerBalance b =
        model::PowerBalanceAt(paper, speed, rope, rope_rate, sway, sway_rate, f[0], f[1]);
    const double pt = model::TrolleyPower(speed, rope, rope_rate, sway, sway_rate, f[0]);
    const double ph = model::HoistPower(rope_rate, f[1]);
    EXPECT_EQ(b.grid, model::SuppliedPower(pt, 0.8) + model::SuppliedPower(ph, 0.8));
    EXPECT_EQ(b.copper + b.friction + b.inertia, 0.0);
  }
}

// Simpson over each interval's uniform samples (they are hit exactly, see ReplayOptions).
double IntegrateOverReplay(const Replay& replay,
                           const std::function<double(const ReplaySample&)>& f) {
  double integral = 0.0;
  std::vector<double> values;
  int current = 0;
  double from = 0.0, to = 0.0;
  auto close = [&] {
    if (values.size() >= 2) integral += Simpson(values, (to - from) / (values.size() - 1));
    values.clear();
  };
  for (const ReplaySample& sample : replay.samples) {
    if (!sample.on_uniform_grid) continue;
    if (sample.interval != current) {
      close();
      current = sample.interval;
    }
    if (values.empty()) from = sample.t;
    to = sample.t;
    values.push_back(f(sample));
  }
  close();
  return integral;
}

model::PowerBalance BalanceAt(const Scenario& s, const ReplaySample& sample) {
  const double* x = sample.state;
  return model::PowerBalanceAt(s, x[model::kSpeed], x[model::kRope], x[model::kRopeRate],
                               x[model::kSway], x[model::kSwayRate], sample.force[0],
                               sample.force[1]);
}

// The replay's own kinetic and potential energy (model::MechanicalEnergy) plus the drives'.
double StoredEnergy(const Scenario& s, const double* x) {
  return model::MechanicalEnergy(s.crane, x) +
         model::DriveKineticEnergy(s, x[model::kSpeed], x[model::kRope], x[model::kRopeRate],
                                   x[model::kSway], x[model::kSwayRate]);
}

TEST(EnergyBalance, TheGridPaysTheMotionEveryLossAndTheAuxiliariesAlongAReplay) {
  const Scenario s = Lossy();
  // Accelerate, coast, brake the trolley while lifting then lowering: every loss and both
  // signs of every drive power occur.
  const std::vector<double> times = {0.0, 0.4, 0.9, 1.3, 1.8};
  const std::vector<std::array<double, 2>> forces = {{0.9, 6.4}, {0.1, 5.6}, {-0.8, 5.9},
                                                     {-0.2, 5.5}};
  const Replay replay = ReplayInputs(s, times, forces);
  ASSERT_TRUE(replay.completed) << replay.failure;
  auto integral = [&](double model::PowerBalance::*part) {
    return IntegrateOverReplay(replay,
                               [&](const ReplaySample& q) { return BalanceAt(s, q).*part; });
  };
  const double grid = integral(&model::PowerBalance::grid);
  const double copper = integral(&model::PowerBalance::copper);
  const double friction = integral(&model::PowerBalance::friction);
  const double conversion = integral(&model::PowerBalance::conversion);
  const double auxiliary = integral(&model::PowerBalance::auxiliary);
  const double stored = StoredEnergy(s, replay.samples.back().state) -
                        StoredEnergy(s, replay.samples.front().state);
  EXPECT_NEAR(auxiliary, 0.05 * 1.8, 1e-12);
  EXPECT_GT(copper, 0.0);
  EXPECT_GT(friction, 0.0);
  EXPECT_GT(conversion, 0.0);
  // The drives' kinetic energy enters as the stored one: the balance closes only if the model's
  // inertia and mechanical powers are those of the dynamics the replay integrated.
  EXPECT_NEAR(grid, stored + copper + friction + conversion + auxiliary, 1e-7 * std::fabs(grid))
      << "grid " << grid << " stored " << stored;
  EXPECT_GT(std::fabs(stored), 10.0 * 1e-7 * std::fabs(grid));
}

TEST(CopperLoss, IsRTimesTheIntegralOfTheSquaredForceAndScalesWithR) {
  // Copper alone (no inertia, no friction): the motor force is the input, constant on each
  // interval, so the loss is sum_k R (F_T,k^2 + F_H,k^2) (t_k+1 - t_k) exactly.
  Scenario s = PaperScenario(kSpatialPhases);
  s.discretization.intervals = 20;
  s.drives.trolley.copper_loss = 2e-3;
  s.drives.hoist.copper_loss = 5e-3;
  const transcription::CollocationProblem problem(s);
  std::vector<double> x(problem.num_variables());
  problem.InitialPoint(x.data());  // any fixed trajectory will do
  double expected = 0.0;
  for (int k = 0; k < problem.num_move_intervals(); ++k) {
    double u[model::kNumInputs], start[transcription::kNumTimePhaseStates],
        end[transcription::kNumTimePhaseStates];
    problem.MoveInputsOf(x.data(), k, u);
    problem.MoveStateAt(x.data(), k, 0.0, start);
    problem.MoveStateAt(x.data(), k, 1.0, end);
    const double duration = end[model::kTime] - start[model::kTime];
    expected += (2e-3 * u[0] * u[0] + 5e-3 * u[1] * u[1]) * duration;
  }
  const EnergyLosses losses = transcription::LossesOf(problem, x.data());
  EXPECT_NEAR(losses.copper, expected, 1e-12 * expected);
  EXPECT_EQ(losses.friction, 0.0);
  // Twice R, same trajectory: twice the loss.
  Scenario doubled = s;
  doubled.drives.trolley.copper_loss *= 2.0;
  doubled.drives.hoist.copper_loss *= 2.0;
  const transcription::CollocationProblem twice(doubled);
  ASSERT_EQ(twice.num_variables(), problem.num_variables());
  EXPECT_NEAR(transcription::LossesOf(twice, x.data()).copper, 2.0 * expected, 1e-12 * expected);
}

}  // namespace
}  // namespace stsopt
