// Slow, energy-heavy moves: a crane-scale scenario without an `objective` block (1 s weighs as
// much as 1 J), whose optimum is a move of minutes (issue 8, item 1's "cases like the one
// above"). The guess's duration from the objective is checked against its closed form; the
// automatic resolution bound applies to that case and to no other built-in or test scenario;
// and the issue's own case converges cold within the 300-iteration target (alpha 0.1 and 0.9),
// with every collocation defect below 1e-6 in the NLP's units, to a plan the drive replay
// verifies; so do three variants of it, two of them still over the target.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "transcription/characteristic_scales.h"
#include "transcription/initial_guess.h"
#include "transcription/resolution_bound.h"

namespace stsopt {
namespace {

constexpr const char* kUnitCase = STSOPT_SOURCE_DIR "/tests/data/real40t-unit.json";

Scenario Load(const std::string& name) {
  Scenario scenario;
  std::string error;
  EXPECT_TRUE(LoadScenario(name, &scenario, &error)) << error;
  return scenario;
}

// Along the half-cosine guess x_p = L (1 - cos(pi t / T)) / 2 of a level move (no stack, the
// same depth at both ends: the hoist does no work) the trolley draws M a v while it speeds up
// and gives back gamma of it while it brakes: E(T) = (1 - gamma) M v_max^2 / 2 with
// v_max = pi L / (2 T), to within the sway's share (l a^2 / (g v^2) ~ 1e-4 here). So
// alpha T + (1 - alpha) E(T) is least at T^3 = (1 - alpha) (1 - gamma) M pi^2 L^2 / (4 alpha).
TEST(SlowMoves, TheGuessDurationMinimisesTheObjectiveInClosedForm) {
  Scenario level = Load(kUnitCase);
  level.stacks.clear();
  level.start.depth = level.end.depth = 30.0;
  const double mass = level.crane.trolley_mass + level.crane.payload_mass;
  const double travel = level.end.x - level.start.x;
  const double gamma = level.regeneration.trolley;
  const transcription::GuessTiming fast = transcription::GuessTimingOf(level);
  for (double alpha : {0.1, 0.5, 0.9}) {
    level.alpha = alpha;
    const double expected = std::cbrt((1.0 - alpha) * (1.0 - gamma) * mass * M_PI * M_PI *
                                      travel * travel / (4.0 * alpha));
    ASSERT_GT(expected, 2.0 * fast.transfer_time) << alpha;  // minutes, against 19 s fast
    EXPECT_NEAR(transcription::ObjectiveTransferTime(level, fast), expected, 2e-3 * expected)
        << alpha;
  }
  // Where a second costs more than the fast move's kinetic losses save, the fast move stays.
  const Scenario paper = PaperScenario();
  const transcription::GuessTiming paper_fast = transcription::GuessTimingOf(paper);
  EXPECT_EQ(transcription::ObjectiveTransferTime(paper, paper_fast), paper_fast.transfer_time);
}

// objective.peak_weight w prices the guess's peak grid power too. On the level move the trolley
// draws M a v = M pi^3 L^2 sin(2 pi t / T) / (8 T^3) at most (the lossless motor's z = P), so
// the objective is alpha T + (1 - alpha) [(1 - gamma) M pi^2 L^2 / (8 T^2) + w M pi^3 L^2 /
// (8 T^3)], least where its derivative vanishes (found here by bisection): a slower move.
TEST(SlowMoves, TheGuessDurationPricesThePeakPower) {
  Scenario level = Load(kUnitCase);
  level.stacks.clear();
  level.start.depth = level.end.depth = 30.0;
  level.alpha = 0.5;
  level.objective.peak_weight = 100.0;  // [J/W]: the peak's term then outweighs the losses'
  const double mass = level.crane.trolley_mass + level.crane.payload_mass;
  const double travel = level.end.x - level.start.x;
  const double gamma = level.regeneration.trolley;
  const double w = level.objective.peak_weight, a = level.alpha;
  auto slope = [&](double T) {
    return a - (1.0 - a) * ((1.0 - gamma) * mass * M_PI * M_PI * travel * travel / (4.0 * T * T * T) +
                            3.0 * w * mass * std::pow(M_PI, 3) * travel * travel /
                                (8.0 * T * T * T * T));
  };
  double lo = 1.0, hi = 1e4;
  for (int i = 0; i < 100; ++i) (slope(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const double expected = 0.5 * (lo + hi);
  const transcription::GuessTiming fast = transcription::GuessTimingOf(level);
  Scenario unpriced = level;
  unpriced.objective.peak_weight = 0.0;
  ASSERT_GT(expected, 1.1 * transcription::ObjectiveTransferTime(unpriced, fast));
  EXPECT_NEAR(transcription::ObjectiveTransferTime(level, fast), expected, 2e-3 * expected);
}

TEST(SlowMoves, OnlyAnEnergyHeavyObjectiveGetsTheAutomaticBound) {
  const Scenario unit = Load(kUnitCase);
  EXPECT_TRUE(transcription::HasAutomaticResolutionBound(unit));
  EXPECT_EQ(transcription::ResolutionBoundOf(unit), transcription::kAutomaticIntervalPeriods);
  for (const std::string& name : {std::string("paper"), std::string("post-panamax-discharge"),
                                  std::string("megamax-load"),
                                  std::string(STSOPT_SOURCE_DIR "/tests/data/real40t.json")}) {
    const Scenario scenario = Load(name);
    EXPECT_FALSE(transcription::HasAutomaticResolutionBound(scenario)) << name;
    EXPECT_FALSE(transcription::ResolutionBoundOf(scenario).has_value()) << name;
  }
  // Not for the single spatial phase, whose end intervals start from rest (a bound there is
  // infeasible on a coarse grid).
  Scenario spatial = unit;
  spatial.discretization.phases = kSpatialPhases;
  EXPECT_FALSE(transcription::ResolutionBoundOf(spatial).has_value());
  // The scenario's own bound wins, and is not called automatic.
  Scenario own = unit;
  own.discretization.max_interval_periods = 0.5;
  EXPECT_FALSE(transcription::HasAutomaticResolutionBound(own));
  EXPECT_EQ(transcription::ResolutionBoundOf(own), 0.5);
}

// A cold solve as a user runs it (timed ends, N 30, d 2, no options): converged within
// `ceiling` iterations under the automatic bound, a slow move several times the fast one, every
// collocation defect below 1e-6 in the NLP's units, and a plan the drive replay verifies and
// ends within 1 cm and 1 cm/s.
void ExpectSlowMoveSolved(const std::string& file, double alpha, int ceiling) {
  Scenario scenario = Load(file);
  scenario.alpha = alpha;
  const Solution solution = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  EXPECT_LE(solution.summary.iterations, ceiling);
  EXPECT_TRUE(solution.resolution_bound_automatic);
  EXPECT_EQ(solution.resolution_bound, transcription::kAutomaticIntervalPeriods);
  const std::string report = ResultReport(solution);
  EXPECT_NE(report.find("set automatically"), std::string::npos) << report;
  EXPECT_NE(report.find("the optimum\n               is a slow move"), std::string::npos)
      << report;
  // A slow move, several times the fast one, that the bound keeps resolved.
  EXPECT_GT(solution.final_time, 3.0 * transcription::EstimatedTransferTime(scenario));

  const Verification verification = Verify(solution);
  const transcription::CharacteristicScales units = transcription::CharacteristicScalesOf(
      scenario, transcription::EstimatedTransferTime(scenario));
  for (int i = 0; i < model::kNumSpatialStates; ++i)
    EXPECT_LT(verification.collocation_defect[i] * units.time / units.State(i), 1e-6)
        << "state " << i;
  EXPECT_TRUE(verification.verified()) << VerificationReport(verification);
  EXPECT_LE(verification.resolution.periods(), 1.05 * transcription::kAutomaticIntervalPeriods);
  const ReplayMeasures& drive = verification.drive.measures;
  EXPECT_LT(std::fabs(drive.end_position_error), 0.01);
  EXPECT_LT(std::fabs(drive.end_depth_error), 0.01);
  EXPECT_LT(std::fabs(drive.end_speed_error), 0.01);
}

// The issue's own case at the energy-heavy alpha 0.1 and the time-heavy 0.9 (measured: 200 and
// 296 iterations, 12 and 16 s; 95.2 s and 90.1 s moves; with IPOPT's monotone fallback in the
// adaptive barrier rule, solve.cpp, 496 and 233).
class IssueCase : public ::testing::TestWithParam<double> {};

TEST_P(IssueCase, WithoutObjectiveScalesConvergesColdWithin300IterationsAndVerifies) {
  ExpectSlowMoveSolved(kUnitCase, GetParam(), 300);
}

INSTANTIATE_TEST_SUITE_P(SlowMoves, IssueCase, ::testing::Values(0.1, 0.9));

// At alpha 1 the energy has no weight: the automatic bound still applies (the scenario's
// scales decide it), but the optimum is the fastest move, and the summary must not call it slow.
TEST(SlowMoves, AtAlphaOneTheSummaryDoesNotCallTheOptimumASlowMove) {
  Scenario scenario = Load(kUnitCase);
  scenario.alpha = 1.0;
  scenario.discretization.intervals = 20;  // measured: 112 iterations, 4 s
  const Solution solution = Solve(scenario, SolveOptions{});
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.FullReport();
  ASSERT_TRUE(solution.resolution_bound_automatic);
  // Independently of the text: a fast move, within 1.5 times the fast guess's duration (the
  // slow ones above take more than 3 times it).
  EXPECT_LT(solution.final_time, 1.5 * transcription::EstimatedTransferTime(scenario));
  const std::string report = ResultReport(solution);
  EXPECT_NE(report.find("set automatically"), std::string::npos) << report;
  EXPECT_EQ(report.find("slow move"), std::string::npos) << report;
  EXPECT_NE(report.find("the optimum is\n               the fastest move"), std::string::npos)
      << report;
}

// Variants of the issue's case, each without an `objective` block (README, "Real scale"):
// real60t-unit (60 t, 60 m travel, rail 50) at alpha 0.1 and real20t-load-unit (20 t, the
// loading direction 50 m -> 0) at 0.5 reproduce the misses of the 300-iteration target, 436
// and 315 measured (9 s each): their optimum lies in a nearly flat valley (when the hoist
// lowers costs the same potential energy; README) along which IPOPT travels for 150-250
// iterations after the objective has settled. Their ceilings guard against worse; the target
// stays open. real10t-75m-unit (10 t, 75 m travel) at 0.5 meets it (243).
struct Variant {
  const char* file;
  double alpha;
  int ceiling;
};

class VariantCase : public ::testing::TestWithParam<Variant> {};

TEST_P(VariantCase, WithoutObjectiveScalesConvergesColdAndVerifies) {
  ExpectSlowMoveSolved(std::string(STSOPT_SOURCE_DIR "/tests/data/") + GetParam().file,
                       GetParam().alpha, GetParam().ceiling);
}

INSTANTIATE_TEST_SUITE_P(SlowMoves, VariantCase,
                         ::testing::Values(Variant{"real60t-unit.json", 0.1, 500},
                                           Variant{"real20t-load-unit.json", 0.5, 400},
                                           Variant{"real10t-75m-unit.json", 0.5, 300}));

}  // namespace
}  // namespace stsopt
