// The time-domain replay: known motions of the time model, the paper solve replayed against the
// issue's independent check, the energy along the collocation states, and a trajectory that
// cuts a stack corner between its grid points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

#include "model/crane_model.h"
#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"
#include "transcription/trajectory_points.h"
#include "verify/replay_sampling.h"

namespace stsopt {
namespace {

using model::kDepth;
using model::kDepthRate;
using model::kPosition;
using model::kRope;
using model::kSway;

std::array<double, kReplayStates> AtRest(double x_p, double depth) {
  std::array<double, kReplayStates> state{};
  state[kPosition] = x_p;
  state[kDepth] = state[kRope] = depth;
  return state;
}

TEST(Replay, HangingStillStaysAtRest) {
  // No trolley force and a rope tension equal to the payload's weight: nothing moves.
  const Scenario scenario = PaperScenario(kSpatialPhases);
  const double weight = scenario.crane.payload_mass * scenario.crane.gravity;
  const std::vector<double> switch_times = {0.0, 0.4, 0.45, 1.7};
  const Replay replay =
      ReplayInputs(scenario, switch_times, {{0.0, weight}, {0.0, weight}, {0.0, weight}});
  ASSERT_TRUE(replay.completed) << replay.failure;
  const std::array<double, kReplayStates> rest = AtRest(scenario.start.x, scenario.start.depth);
  for (const ReplaySample& sample : replay.samples)
    for (int i = 0; i < kReplayStates; ++i)
      EXPECT_NEAR(sample.state[i], rest[i], 1e-9) << "state " << i << " at t " << sample.t;
  EXPECT_EQ(replay.samples.back().t, switch_times.back());
  for (size_t k = 0; k + 1 < switch_times.size(); ++k) {  // every switch time is hit exactly
    int hits = 0;
    for (const ReplaySample& sample : replay.samples) hits += sample.t == switch_times[k];
    EXPECT_GE(hits, 1) << "switch time " << switch_times[k];
  }
}

TEST(Replay, VerticalHoistingFollowsTheParabolaOfEachInterval) {
  // Hanging straight down with F_T = 0 the payload only moves vertically, with the constant
  // acceleration g - F_H / m2 of each interval: an exact reference for the input switching.
  const Scenario scenario = PaperScenario(kSpatialPhases);
  const double m2 = scenario.crane.payload_mass, g = scenario.crane.gravity;
  const std::vector<double> switch_times = {0.0, 0.3, 0.35, 1.0};
  const std::vector<std::array<double, 2>> inputs = {
      {0.0, 0.9 * m2 * g}, {0.0, 1.2 * m2 * g}, {0.0, 1.05 * m2 * g}};
  const Replay replay = ReplayInputs(scenario, switch_times, inputs);
  ASSERT_TRUE(replay.completed) << replay.failure;

  std::vector<double> depth_at_switch = {scenario.start.depth}, rate_at_switch = {0.0};
  for (size_t k = 0; k < inputs.size(); ++k) {
    const double a = g - inputs[k][1] / m2, span = switch_times[k + 1] - switch_times[k];
    depth_at_switch.push_back(depth_at_switch[k] + rate_at_switch[k] * span +
                              0.5 * a * span * span);
    rate_at_switch.push_back(rate_at_switch[k] + a * span);
  }
  for (const ReplaySample& sample : replay.samples) {
    const int k = sample.interval;
    const double a = g - inputs[k][1] / m2, s = sample.t - switch_times[k];
    const double depth = depth_at_switch[k] + rate_at_switch[k] * s + 0.5 * a * s * s;
    EXPECT_NEAR(sample.state[kDepth], depth, 1e-9) << "t " << sample.t;
    EXPECT_NEAR(sample.state[kRope], depth, 1e-9) << "t " << sample.t;
    EXPECT_NEAR(sample.state[kDepthRate], rate_at_switch[k] + a * s, 1e-9) << "t " << sample.t;
    EXPECT_NEAR(sample.state[kPosition], scenario.start.x, 1e-12);
    EXPECT_NEAR(sample.state[kSway], 0.0, 1e-12);
  }
}

// Period of the sway from its zero crossings, released at rest from theta0 with F_T = 0.
struct SwayRun {
  double period = 0.0;
  double rope_drift = 0.0;  // largest |l - l0|
};

SwayRun ReleaseSway(const CraneParameters& crane, double rope, double theta0, double duration) {
  std::array<double, kReplayStates> start{};
  start[kPosition] = rope * std::sin(theta0);
  start[kDepth] = rope * std::cos(theta0);
  start[kRope] = rope;
  start[kSway] = theta0;
  // At first order F_H = m2 g holds the rope length. At second order the rope equation's
  // theta terms average to g theta0^2 / 4 over a swing, which would lengthen the rope by
  // millimetres over a few periods (and the period by ~0.05 %); a tension raised by that mean
  // cancels it, so the period measured is the one of a rope of constant length.
  const double tension = crane.payload_mass * crane.gravity * (1.0 + 0.25 * theta0 * theta0);
  ReplayOptions options;
  options.samples_per_interval = 2000;
  const Replay replay = ReplayInputsFrom(crane, start, {0.0, duration}, {{0.0, tension}}, options);
  EXPECT_TRUE(replay.completed) << replay.failure;
  SwayRun run;
  std::vector<double> crossings;
  for (size_t i = 1; i < replay.samples.size(); ++i) {
    const ReplaySample& a = replay.samples[i - 1];
    const ReplaySample& b = replay.samples[i];
    run.rope_drift = std::max(run.rope_drift, std::fabs(b.state[kRope] - rope));
    if (a.state[kSway] * b.state[kSway] < 0.0)
      crossings.push_back(a.t + (b.t - a.t) * a.state[kSway] / (a.state[kSway] - b.state[kSway]));
  }
  EXPECT_GE(crossings.size(), 4u);
  if (crossings.size() >= 2)  // zero crossings are half a period apart
    run.period = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  return run;
}

TEST(Replay, SmallSwayHasThePendulumPeriodOfAFreeTrolley) {
  // Linearized at theta = 0 with F_T = 0 and F_H = m2 g the sway equation reads
  //   l theta'' = -(g + F_H / m1) theta = -g (m1 + m2) / m1 theta,
  // because the rope's pull accelerates the free trolley towards the payload. So the period is
  // 2 pi sqrt(l / g * m1 / (m1 + m2)): shorter than the fixed-pivot 2 pi sqrt(l / g).
  const CraneParameters crane;  // the paper's 1.2 kg trolley, 0.6 kg payload
  const double rope = 0.5;
  const double mass_ratio = crane.trolley_mass / (crane.trolley_mass + crane.payload_mass);
  const double free_trolley = 2.0 * M_PI * std::sqrt(rope / crane.gravity * mass_ratio);
  const double fixed_pivot = 2.0 * M_PI * std::sqrt(rope / crane.gravity);
  const SwayRun run = ReleaseSway(crane, rope, 0.01, 3.2 * free_trolley);
  EXPECT_NEAR(run.period / free_trolley, 1.0, 1e-3);
  EXPECT_GT(std::fabs(run.period / fixed_pivot - 1.0), 0.1);  // the two really differ here
  EXPECT_LT(run.rope_drift, 1e-4);
}

TEST(Replay, SmallSwayUnderAHeavyTrolleyHasTheFixedPivotPeriod) {
  // The 2 pi sqrt(l / g) assumes a fixed pivot: a trolley 10^6 times the payload.
  CraneParameters crane;
  crane.trolley_mass = 1e6;
  const double rope = 0.5;
  const double fixed_pivot = 2.0 * M_PI * std::sqrt(rope / crane.gravity);
  const SwayRun run = ReleaseSway(crane, rope, 0.01, 3.2 * fixed_pivot);
  EXPECT_NEAR(run.period / fixed_pivot, 1.0, 1e-3);
  EXPECT_LT(run.rope_drift, 1e-4);
}

TEST(ReplaySampling, AStepThatRoundsOntoASampleTimeMarksIt) {
  // Sample times 0.5 and 1 on [0, 1]. From t = 0.25 the proposal 0.25 - 2^-55 (the double just
  // below 0.25) is shorter than the 0.25 left, so the step is not sized to reach 0.5, but
  // 0.25 + (0.25 - 2^-55) rounds to 0.5 (the doubles below 0.5 are 2^-54 apart; the tie goes to
  // the even 0.5). That sample must count as on the grid, or the interval's Simpson rule gets
  // one value too few and a wrong spacing.
  const double shorter = std::nextafter(0.25, 0.0);
  ASSERT_LT(shorter, 0.25);
  ASSERT_EQ(0.25 + shorter, 0.5);
  std::vector<double> proposals = {shorter, 0.25, 0.25, 0.25};
  size_t next = 0;
  auto try_step = [&](double& t, double& step) {
    t += step;
    step = proposals.at(next++);
    return true;
  };
  std::vector<std::pair<double, bool>> visited;  // (t, on the grid)
  double t = 0.0, free_step = 0.25;
  auto visit = [&](bool on_grid) {
    visited.emplace_back(t, on_grid);
    return true;
  };
  ASSERT_EQ(WalkSampleTimes(0.0, 1.0, 2, &t, &free_step, try_step, visit), SampleWalk::kDone);
  const std::vector<std::pair<double, bool>> expected = {
      {0.25, false}, {0.5, true}, {0.75, false}, {1.0, true}};
  EXPECT_EQ(visited, expected);
  EXPECT_EQ(free_step, 0.25);  // the rounded step was a full one: its proposal carries on
}

TEST(ReplaySampling, RejectedStepsRetryShorterAndUnderflowIsReported) {
  double t = 0.0, free_step = 0.5;
  int tries = 0;
  auto halve = [&](double&, double& step) {
    ++tries;
    step *= 0.5;
    return false;
  };
  auto visit = [](bool) { return true; };
  EXPECT_EQ(WalkSampleTimes(0.0, 1.0, 2, &t, &free_step, halve, visit),
            SampleWalk::kStepUnderflow);
  EXPECT_EQ(t, 0.0);
  EXPECT_LT(free_step, 1e-14);
  EXPECT_GT(tries, 40);
}

TEST(Replay, RejectsSwitchTimesThatDoNotFitTheInputs) {
  const Scenario scenario = PaperScenario(kSpatialPhases);
  EXPECT_FALSE(ReplayInputs(scenario, {0.0, 1.0}, {{0.0, 1.0}, {0.0, 1.0}}).completed);
  const Replay backwards = ReplayInputs(scenario, {0.0, 1.0, 0.5}, {{0.0, 1.0}, {0.0, 1.0}});
  EXPECT_FALSE(backwards.completed);
  EXPECT_FALSE(backwards.failure.empty());
}

// ---------------------------------------------------------------------------------------------
// The paper scenario at alpha 0.5, d = 1, uniform grid; solved once per N on first use.
struct Verified {
  Solution solution;
  Verification verification;
};

const Verified& PaperAt(int intervals) {
  static std::map<int, Verified> cache;
  auto found = cache.find(intervals);
  if (found != cache.end()) return found->second;
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = intervals;
  Verified& v = cache[intervals];
  v.solution = Solve(scenario, SolveOptions{});
  v.verification = Verify(v.solution);
  const Verification& r = v.verification;
  std::printf(
      "[ paper N=%d ] end: x_p %+.2f mm, speed %+.2f mm/s, depth %+.2f mm, rope %+.2f mm, "
      "sway %+.2f mrad, sway rate %+.1f mrad/s; replay clearance %+.2f mm at x_p %.4f; "
      "energy epigraph %.5f, polynomial %.5f, replay %.5f J\n",
      intervals, 1e3 * r.open_loop.end_position_error, 1e3 * r.open_loop.end_speed_error,
      1e3 * r.open_loop.end_depth_error, 1e3 * r.open_loop.end_rope_error,
      1e3 * r.open_loop.end_sway_error, 1e3 * r.open_loop.end_sway_rate_error,
      1e3 * r.open_loop.clearance, r.open_loop.clearance_x, r.epigraph_energy, r.polynomial_energy,
      r.open_loop.energy);
  return v;
}

TEST(PaperReplay, AgreesWithTheIndependentCheckAndShrinksWithTheGrid) {
  // Issue 4: at N = 100 the replay ends 2.6 cm too deep, at 5 cm/s, with 0.02 rad of sway, and
  // dips 1.3 cm into the stack just before x = 0.9.
  const Verified& paper = PaperAt(100);
  ASSERT_TRUE(paper.solution.summary.converged()) << paper.solution.summary.FullReport();
  const Verification& v = paper.verification;
  ASSERT_TRUE(v.open_loop.replayed) << v.reason;
  EXPECT_NEAR(v.open_loop.end_depth_error, 0.026, 0.2 * 0.026);
  EXPECT_NEAR(std::fabs(v.open_loop.end_speed_error), 0.05, 0.2 * 0.05);
  EXPECT_NEAR(std::fabs(v.open_loop.end_sway_error), 0.02, 0.2 * 0.02);
  EXPECT_NEAR(v.open_loop.clearance, -0.013, 0.2 * 0.013);
  EXPECT_GT(v.open_loop.clearance_x, 0.85);
  EXPECT_LE(v.open_loop.clearance_x, 0.9 + 1e-9);
  EXPECT_TRUE(v.open_loop.hits_stack);
  EXPECT_FALSE(v.verified());
  EXPECT_NE(v.reason.find("stack"), std::string::npos);
  EXPECT_NEAR(v.open_loop.final_time, paper.solution.final_time, 1e-12);
  EXPECT_NE(VerificationReport(v).find("NOT verified"), std::string::npos);

  const Verification* previous = nullptr;
  for (int intervals : {50, 100, 200}) {
    const Verified& run = PaperAt(intervals);
    ASSERT_TRUE(run.solution.summary.converged()) << "N " << intervals;
    const Verification& current = run.verification;
    ASSERT_TRUE(current.open_loop.replayed) << "N " << intervals << ": " << current.reason;
    if (previous != nullptr) {
      SCOPED_TRACE(::testing::Message() << "N " << intervals << " against N / 2");
      EXPECT_LT(std::fabs(current.open_loop.end_depth_error),
                std::fabs(previous->open_loop.end_depth_error));
      EXPECT_LT(std::fabs(current.open_loop.end_speed_error),
                std::fabs(previous->open_loop.end_speed_error));
      EXPECT_LT(std::fabs(current.open_loop.end_sway_error),
                std::fabs(previous->open_loop.end_sway_error));
      EXPECT_GT(current.open_loop.clearance, previous->open_loop.clearance);
    }
    previous = &current;
  }
}

TEST(PaperReplay, TheRecommendedSettingIsVerifiedAndTenTimesMoreAccurate) {
  // scenarios/paper_recommended.json: the full cosine grid (N = 150, d = 1), which makes the
  // end intervals short in time, and a 1 mm margin for the replay's remaining drift.
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(LoadScenario(STSOPT_SOURCE_DIR "/scenarios/paper_recommended.json", &scenario,
                           &error))
      << error;
  const Solution solution = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  const Verification v = Verify(solution);
  ASSERT_TRUE(v.open_loop.replayed) << v.reason;
  EXPECT_TRUE(v.verified()) << VerificationReport(v);
  EXPECT_GE(v.open_loop.clearance, 0.0);
  const Verification& paper = PaperAt(100).verification;
  EXPECT_LT(std::fabs(v.open_loop.end_depth_error),
            0.1 * std::fabs(paper.open_loop.end_depth_error));
  EXPECT_LT(std::fabs(v.open_loop.end_speed_error),
            0.1 * std::fabs(paper.open_loop.end_speed_error));
  EXPECT_LT(std::fabs(v.open_loop.end_position_error), 1e-3);  // under a millimetre
}

TEST(PaperReplay, EnergyAlongTheCollocationStatesIsJustBelowTheEpigraph) {
  // The epigraph z >= max(P, gamma P) can only overestimate; the issue found 0.25 % at N = 100.
  const Verification& v = PaperAt(100).verification;
  EXPECT_GT(v.polynomial_energy, 0.0);
  EXPECT_LE(v.polynomial_energy, v.epigraph_energy * (1.0 + 1e-6));
  const double overestimate = v.epigraph_energy / v.polynomial_energy - 1.0;
  EXPECT_NEAR(overestimate, 0.0025, 0.0005);
  EXPECT_NEAR(v.epigraph_energy, PaperAt(100).solution.energy_total(), 1e-15);
}

TEST(PaperReplay, TheSolutionHoldsAtItsCollocationPointsAndBetweenItsGridPoints) {
  // With d = 1 the states are linear between grid points and every stack edge is a grid point,
  // so the collocation polynomial itself stays clear; the replay drifting off it is what hits.
  const Verification& v = PaperAt(100).verification;
  EXPECT_GE(v.polynomial_clearance, -1e-6);
  EXPECT_LT(v.max_collocation_defect, 1e-5);
  EXPECT_GE(v.max_collocation_defect, 0.0);
  EXPECT_LT(v.collocation_defect[model::kTime], 1e-5);
}

// ---------------------------------------------------------------------------------------------
TEST(PolynomialClearance, CatchesAStackCornerCutBetweenGridPoints) {
  // One stack on [0.4, 1] leaves 0.45 m of depth above it, the ground 0.75 m. Four intervals
  // in x_p with grid points 0, 0.25, 0.5, 0.75, 1 and straight-line states (d = 1): deep at
  // 0.25 (0.70, clear of the ground) and on the stack top at 0.5 (0.45). Every grid and
  // collocation point is clear, yet the line passes the edge at 0.4 at depth 0.55: 0.1 m into
  // the stack.
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.name = "corner";
  scenario.stacks = {{0.4, 1.0, 0.30}};
  scenario.discretization.intervals = 4;
  scenario.discretization.degree = 1;
  std::string error;
  ASSERT_TRUE(scenario.IsValid(&error)) << error;

  const transcription::CollocationProblem problem(scenario);
  const transcription::VariableLayout& layout = problem.layout();
  std::vector<double> x(problem.num_variables(), 0.0);
  const double depths[] = {0.30, 0.70, 0.45, 0.35, 0.30};
  const double speeds[] = {0.0, 0.5, 0.5, 0.5, 0.0};
  for (int node = 0; node < layout.num_nodes(); ++node) {
    x[layout.state(node, model::kTime)] = 0.5 * node;
    x[layout.state(node, model::kSpatialSpeed)] = speeds[node];
    x[layout.state(node, model::kSpatialDepth)] = depths[node];
    x[layout.state(node, model::kSpatialRope)] = depths[node];
  }
  const double weight = scenario.crane.payload_mass * scenario.crane.gravity;
  for (int k = 0; k < layout.intervals(); ++k) x[layout.input(k, model::kHoistForce)] = weight;

  for (const TrajectoryPoint& point : transcription::TrajectoryOf(problem, x.data()))
    ASSERT_GE(point.clearance, 0.0) << "x_p " << point.x_p;

  Solution solution;
  solution.scenario = scenario;
  solution.iterate.x = x;
  const Verification v = Verify(solution);
  EXPECT_NEAR(v.polynomial_clearance, -0.10, 1e-12);
  EXPECT_NEAR(v.polynomial_clearance_x, 0.4, 1e-12);

  // Sampling only the grid points still finds it: the edge itself is always checked.
  VerifyOptions grid_only;
  grid_only.polynomial_samples = 1;
  const Verification edges_only = Verify(solution, grid_only);
  EXPECT_NEAR(edges_only.polynomial_clearance, -0.10, 1e-12);

  // The payload of this replay never leaves the start (F_T = 0, F_H = m2 g), so it is clear.
  EXPECT_TRUE(v.open_loop.replayed) << v.reason;
  EXPECT_FALSE(v.open_loop.hits_stack);
  EXPECT_NEAR(v.open_loop.clearance, scenario.MaxDepthAt(scenario.start.x) - scenario.start.depth,
              1e-9);
}

TEST(Verify, ReportsASolutionWithoutIterate) {
  Solution solution;
  solution.scenario = PaperScenario(kSpatialPhases);
  const Verification v = Verify(solution);
  EXPECT_FALSE(v.open_loop.replayed);
  EXPECT_FALSE(v.verified());
  EXPECT_FALSE(v.reason.empty());
  EXPECT_NE(VerificationReport(v).find("not replayed"), std::string::npos);
}

}  // namespace
}  // namespace stsopt
