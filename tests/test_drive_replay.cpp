// The drive-level replay: the PI speed loop against closed forms on a pure mass, the loop
// switched off against the open-loop replay, and both replays on the paper and a 40 t crane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/crane_model.h"
#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {
namespace {

using namespace model;

std::array<double, kReplayStates> HangingAt(const Scenario& scenario) {
  std::array<double, kReplayStates> start{};
  start[kPosition] = scenario.start.x;
  start[kDepth] = start[kRope] = scenario.start.depth;
  return start;
}

// Hanging straight down with the trolley still, the hoist is a pure mass m2: d(-dl)/dt =
// (F_H - m2 g) / m2. With Kp = m2 w and Ki = m2 w^2 / 4 the loop's characteristic polynomial
// is (s + w/2)^2.
TEST(DriveSpeedLoop, FollowsAHoistingSpeedStepAsTheCriticallyDampedClosedForm) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  const double m2 = scenario.crane.payload_mass, g = scenario.crane.gravity;
  const SpeedLoops loops = SpeedLoopsFor(scenario);
  const double w = scenario.drives.speed_loop_bandwidth, a = 0.5 * w;
  ASSERT_DOUBLE_EQ(loops.proportional[kHoistDrive], m2 * w);
  ASSERT_DOUBLE_EQ(loops.integral[kHoistDrive], m2 * w * w / 4);
  const double v0 = 0.1;  // hoisting, so dl_ref = -v0
  const SpeedReferenceAt reference = [&](int, double) { return SpeedReference{0.0, -v0}; };
  const Replay replay = ReplayDrivesFrom(scenario.crane, HangingAt(scenario), {0.0, 0.6, 1.6},
                                         {{0.0, m2 * g}, {0.0, m2 * g}}, reference, loops);
  ASSERT_TRUE(replay.completed) << replay.failure;
  // V/V_ref = (2a s + a^2) / (s + a)^2: v(t) = v0 (1 - e^-at + a t e^-at), 13.5 % overshoot
  // (1 + e^-2) at t = 2 / a.
  double peak = 0.0;
  for (const ReplaySample& sample : replay.samples) {
    const double t = sample.t, decay = std::exp(-a * t);
    const double hoisting = v0 * (1.0 - decay + a * t * decay);
    EXPECT_NEAR(-sample.state[kRopeRate], hoisting, 1e-8) << "t " << t;
    EXPECT_NEAR(sample.state[kSway], 0.0, 1e-12);
    EXPECT_NEAR(sample.state[kPosition], scenario.start.x, 1e-12);
    EXPECT_NEAR(sample.force[kTrolleyForce], 0.0, 1e-12);
    EXPECT_FALSE(sample.clipped[kHoistDrive]);
    peak = std::max(peak, -sample.state[kRopeRate]);
  }
  EXPECT_NEAR(peak, v0 * (1.0 + std::exp(-2.0)), 1e-6);
}

TEST(DriveSpeedLoop, RejectsAWrongFeedforwardWithNoSteadyStateError) {
  // The planned hoist force is D too strong. The loop sees a step disturbance:
  // V = D / (m2 (s + a)^2), so v(t) = (D / m2) t e^-at, and the integrator ends at -D / Ki.
  Scenario scenario = PaperScenario(kSpatialPhases);
  const double m2 = scenario.crane.payload_mass, g = scenario.crane.gravity, D = 0.3;
  const SpeedLoops loops = SpeedLoopsFor(scenario);
  const double a = 0.5 * scenario.drives.speed_loop_bandwidth;
  const SpeedReferenceAt at_rest = [](int, double) { return SpeedReference{}; };
  const double duration = 20.0 / a;
  const Replay replay = ReplayDrivesFrom(scenario.crane, HangingAt(scenario), {0.0, duration},
                                         {{0.0, m2 * g + D}}, at_rest, loops);
  ASSERT_TRUE(replay.completed) << replay.failure;
  for (const ReplaySample& sample : replay.samples) {
    const double hoisting = D / m2 * sample.t * std::exp(-a * sample.t);
    EXPECT_NEAR(-sample.state[kRopeRate], hoisting, 1e-8) << "t " << sample.t;
  }
  const ReplaySample& end = replay.samples.back();
  EXPECT_NEAR(end.state[kRopeRate], 0.0, 1e-6);  // (D/m2) (20/a) e^-20
  EXPECT_NEAR(end.force[kHoistDrive], m2 * g, 1e-5);  // the loop took the error out
  // Without the loop the same force accelerates the payload upward for good.
  const Replay open = ReplayInputsFrom(scenario.crane, HangingAt(scenario), {0.0, duration},
                                       {{0.0, m2 * g + D}});
  EXPECT_NEAR(-open.samples.back().state[kRopeRate], D / m2 * duration, 1e-6);
}

TEST(DriveSpeedLoop, ClipsTheForceAtItsLimitAndStillReachesTheSpeed) {
  // A 1 m/s hoisting step asks for m2 g + Kp * 1 = 8.9 N, above the 8 N hoist limit.
  Scenario scenario = PaperScenario(kSpatialPhases);
  const double m2 = scenario.crane.payload_mass, g = scenario.crane.gravity;
  const SpeedLoops loops = SpeedLoopsFor(scenario);
  const SpeedReferenceAt reference = [](int, double) { return SpeedReference{0.0, -1.0}; };
  const Replay replay = ReplayDrivesFrom(scenario.crane, HangingAt(scenario), {0.0, 6.0},
                                         {{0.0, m2 * g}}, reference, loops);
  ASSERT_TRUE(replay.completed) << replay.failure;
  EXPECT_TRUE(replay.samples.front().clipped[kHoistDrive]);
  double largest = 0.0;
  for (const ReplaySample& sample : replay.samples) largest = std::max(largest,
                                                                       sample.force[kHoistDrive]);
  EXPECT_DOUBLE_EQ(largest, scenario.limits.hoist_force.max);
  // Clipped, the payload accelerates at (8 N - m2 g) / m2 at most, and still reaches 1 m/s.
  EXPECT_NEAR(-replay.samples.back().state[kRopeRate], 1.0, 1e-3);
  EXPECT_FALSE(replay.samples.back().clipped[kHoistDrive]);
}

// The paper at a small N: quick, and its replays are far enough off the plan to tell apart.
Solution SolvedPaper(int intervals) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = intervals;
  return Solve(scenario, SolveOptions{});
}

TEST(DriveReplay, WithTheLoopsOffIsTheOpenLoopReplay) {
  Solution solution = SolvedPaper(20);
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  solution.scenario.drives.speed_loop_bandwidth = 0.0;
  // IPOPT leaves the forces within 1e-8 (relative) of their limits, on either side, and the
  // drive replay clips them there; with limits 1 % wider no force is clipped, so the two
  // replays integrate the same forces.
  for (Range* force : {&solution.scenario.limits.trolley_force,
                       &solution.scenario.limits.hoist_force}) {
    const double margin = 0.01 * (force->max - force->min);
    force->min -= margin;
    force->max += margin;
  }
  const Verification v = Verify(solution);
  ASSERT_TRUE(v.open_loop.replayed && v.drive.measures.replayed) << v.reason;
  const ReplayMeasures& d = v.drive.measures;
  EXPECT_EQ(v.drive.loops.proportional[0], 0.0);
  // The drive replay integrates two more states, so its steps differ: equal to the tolerance.
  const double tolerance = 1e-7;
  EXPECT_NEAR(d.end_position_error, v.open_loop.end_position_error, tolerance);
  EXPECT_NEAR(d.end_speed_error, v.open_loop.end_speed_error, tolerance);
  EXPECT_NEAR(d.end_depth_error, v.open_loop.end_depth_error, tolerance);
  EXPECT_NEAR(d.end_rope_rate_error, v.open_loop.end_rope_rate_error, tolerance);
  EXPECT_NEAR(d.end_sway_error, v.open_loop.end_sway_error, tolerance);
  EXPECT_NEAR(d.end_sway_rate_error, v.open_loop.end_sway_rate_error, tolerance);
  EXPECT_NEAR(d.clearance, v.open_loop.clearance, tolerance);
  EXPECT_NEAR(d.energy, v.open_loop.energy, tolerance);
  EXPECT_NEAR(d.deviation.payload_depth, v.open_loop.deviation.payload_depth, tolerance);
  EXPECT_EQ(v.drive.force_beyond_plan[0], 0.0);  // the plan's forces, exactly
  EXPECT_EQ(v.drive.force_beyond_plan[1], 0.0);
  EXPECT_FALSE(v.drive.clipped[0] || v.drive.clipped[1]);
  EXPECT_EQ(v.verified(), !v.open_loop.hits_stack && v.drive.keeps_limits);
}

// The figures draw the replay that decided: Verify hands out its samples, and they end where its
// measures say (the end errors), so no second replay is needed to draw it.
TEST(DriveReplay, VerifyHandsOutTheSamplesOfTheReplayThatDecided) {
  const Solution solution = SolvedPaper(20);
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  Replay driven;
  const Verification v = Verify(solution, {}, &driven);
  ASSERT_TRUE(driven.completed && v.drive.measures.replayed) << driven.failure;
  const ReplaySample& last = driven.samples.back();
  EXPECT_NEAR(last.t, v.drive.measures.final_time, 1e-12);
  EXPECT_NEAR(last.state[kPosition] - solution.scenario.end.x,
              v.drive.measures.end_position_error, 1e-12);
  EXPECT_NEAR(last.state[kDepth] - solution.scenario.end.depth, v.drive.measures.end_depth_error,
              1e-12);
  // The same as a replay run again.
  Replay again;
  Verify(solution, {}, &again);
  ASSERT_EQ(again.samples.size(), driven.samples.size());
  EXPECT_EQ(again.samples.back().state[kPosition], last.state[kPosition]);
  // A solution Verify cannot replay says why, in the replay too.
  Solution foreign = solution;
  foreign.iterate.x.pop_back();
  Replay none;
  const Verification refused = Verify(foreign, {}, &none);
  EXPECT_FALSE(none.completed);
  EXPECT_EQ(none.failure, refused.reason);
  EXPECT_NE(none.failure.find("NLP variables"), std::string::npos) << none.failure;
}

TEST(DriveReplay, TracksThePaperPlanFarBetterThanTheOpenLoopReplay) {
  // Measured at N = 100, 5 rad/s: the open-loop replay ends 25.7 mm too deep and dips 13.4 mm
  // into the stack at x = 0.9; the drive replay ends 0.8 mm deep and dips 1.8 mm. Its trolley
  // rides the +-1 N limit (clipped), so the trolley speed error stays about the same (23 against
  // 25 mm/s); the hoist has room and the rope follows the plan 7x closer.
  const Solution solution = SolvedPaper(100);
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const Verification v = Verify(solution);
  ASSERT_TRUE(v.open_loop.replayed && v.drive.measures.replayed) << v.reason;
  const ReplayMeasures& d = v.drive.measures;
  const PlanDeviation& open = v.open_loop.deviation;
  std::printf("[ paper N=100 ] %s", VerificationReport(v).c_str());
  EXPECT_LT(std::fabs(d.end_depth_error), 0.1 * std::fabs(v.open_loop.end_depth_error));
  EXPECT_LT(std::fabs(d.end_rope_error), 0.1 * std::fabs(v.open_loop.end_rope_error));
  EXPECT_LT(d.deviation.payload_depth, 0.15 * open.payload_depth);
  EXPECT_LT(d.deviation.rope_speed, 0.25 * open.rope_speed);
  EXPECT_LT(d.deviation.trolley_speed, 1.1 * open.trolley_speed);
  EXPECT_GT(d.clearance, 0.25 * v.open_loop.clearance);  // both negative: a quarter as deep
  EXPECT_TRUE(v.drive.clipped[kTrolleyDrive]);
  // The paper's setting stays unverified, now by 1.8 mm instead of 13.4 mm.
  EXPECT_TRUE(d.hits_stack);
  EXPECT_FALSE(v.verified());
  EXPECT_NE(v.reason.find("drive replay hits a stack"), std::string::npos) << v.reason;
}

TEST(DriveReplay, EndsAFortyTonneMoveFarCloserThanTheOpenLoopReplay) {
  // tests/data/real40t.json (the case: 30 t trolley, 40 t payload, 45 m rail, 50 m
  // of travel, N = 100 uniform). Measured at 5 rad/s, drive against open loop: end depth
  // 12.9 against 41.2 mm, end speed 97 against 242 mm/s, largest trolley speed error 95 against
  // 323 mm/s. The end position is not better (205 against 155 mm): 8.6 mrad of sway on 40 m of
  // rope, which no speed loop removes, and a trolley that lags while its plan rides the 60 kN
  // limit. Both replays hit a stack (the drive replay at x = 45 by 0.85 m, lowering on time with
  // the trolley behind): this plan is not executable without a force reserve.
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(LoadScenario(STSOPT_SOURCE_DIR "/tests/data/real40t.json", &scenario, &error))
      << error;
  // The numbers below are the single phase's (N 100, d 1), where the replays differ most.
  scenario.discretization = DefaultDiscretization(kSpatialPhases);
  const Solution solution = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const Verification v = Verify(solution);
  ASSERT_TRUE(v.open_loop.replayed && v.drive.measures.replayed) << v.reason;
  const ReplayMeasures& d = v.drive.measures;
  std::printf("[ real40t ] %s", VerificationReport(v).c_str());
  EXPECT_LT(std::fabs(d.end_depth_error), 0.020);
  EXPECT_LT(std::fabs(d.end_rope_error), 0.020);
  EXPECT_LT(std::fabs(d.end_speed_error), 0.130);
  EXPECT_LT(std::fabs(d.end_depth_error), 0.5 * std::fabs(v.open_loop.end_depth_error));
  EXPECT_LT(std::fabs(d.end_speed_error), 0.5 * std::fabs(v.open_loop.end_speed_error));
  EXPECT_LT(std::fabs(d.end_rope_rate_error), 0.5 * std::fabs(v.open_loop.end_rope_rate_error));
  EXPECT_LT(d.deviation.trolley_speed, 0.5 * v.open_loop.deviation.trolley_speed);
  EXPECT_LT(d.deviation.rope_speed, 0.8 * v.open_loop.deviation.rope_speed);
  EXPECT_TRUE(v.drive.clipped[kTrolleyDrive]);
  EXPECT_FALSE(v.verified());
}

}  // namespace
}  // namespace stsopt
