// The command line's own arithmetic: the sweep's time estimate, the option suggestions and the
// advice for a plan that is not verified.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "not_verified_advice.h"
#include "option_suggestion.h"
#include "solve_progress.h"
#include "sweep_eta.h"

namespace {

using stsopt::ParetoPoint;
using stsopt::StartKind;
using stsopt::cli::EditDistance;
using stsopt::cli::SweepEta;

ParetoPoint Point(StartKind start, int iterations, double wall_time) {
  ParetoPoint p;
  p.start = start;
  p.iterations = iterations;
  p.wall_time = wall_time;
  return p;
}

// What the sweep plans, which the estimate is fed with: ceil(alphas / chain length) chains.
TEST(SweepEta, IsFedTheChainsAsTheSweepCutsThem) {
  stsopt::ParetoOptions options;
  options.chain_length = 25;
  options.jobs = 2;
  for (auto [alphas, chains] : {std::pair{99, 4}, {100, 4}, {101, 5}, {1, 1}}) {
    options.alphas.assign(alphas, 0.5);  // only the count matters to the plan
    EXPECT_EQ(options.PlannedChains(), chains) << alphas << " alphas";
    EXPECT_EQ(options.PlannedColdStarts(), chains) << alphas << " alphas";
    EXPECT_EQ(options.PlannedWorkers(), std::min(2, chains)) << alphas << " alphas";
  }
  options.continuation = false;  // --cold: every alpha cold and its own chain
  EXPECT_EQ(options.PlannedColdStarts(), 1);
  options.alphas.assign(9, 0.5);  // fewer than a chain_length, and still both workers busy
  EXPECT_EQ(options.PlannedChains(), 9);
  EXPECT_EQ(options.PlannedWorkers(), 2);
  options.alphas.assign(99, 0.5);
  EXPECT_EQ(options.PlannedColdStarts(), 99);
  options.jobs = 8;
  EXPECT_EQ(options.PlannedWorkers(), 8);
}

// The README's default sweep: 99 alphas in 4 chains on 2 workers, a cold start ~90 iterations,
// a warm step ~23, 10 ms an iteration. What is left after each step, summed by hand.
TEST(SweepEta, AfterTheFirstColdStartIsNotTheLinearGuess) {
  SweepEta eta(99, 4, 2);
  EXPECT_LT(eta.SecondsLeft(), 0.0);  // nothing known yet
  eta.Add(Point(StartKind::kCold, 90, 0.9));
  // 3 cold starts of 90 and 95 warm steps of 90 / 4 iterations, 0.01 s each, on 2 workers.
  const double expected = 0.01 * (3 * 90 + 95 * 22.5) / 2;
  EXPECT_NEAR(eta.SecondsLeft(), expected, 1e-12);
  // "elapsed x remaining / done" would say 0.9 x 98 = 88 s; the estimate is 12 s.
  EXPECT_LT(eta.SecondsLeft(), 0.9 * 98 / 5);
  eta.Add(Point(StartKind::kCold, 110, 1.1));
  eta.Add(Point(StartKind::kWarm, 20, 0.2));
  eta.Add(Point(StartKind::kColdAfterWarm, 40, 0.4));  // a retried warm step counts as warm
  const double per_iteration = (0.9 + 1.1 + 0.2 + 0.4) / (90 + 110 + 20 + 40);
  EXPECT_NEAR(eta.SecondsLeft(), per_iteration * (2 * 100 + 93 * 30.0) / 2, 1e-12);
}

TEST(SweepEta, EndsAtZero) {
  SweepEta eta(3, 1, 1);  // one chain: one worker does it all
  eta.Add(Point(StartKind::kCold, 100, 1.0));
  EXPECT_NEAR(eta.SecondsLeft(), 0.01 * 2 * 25.0, 1e-12);
  eta.Add(Point(StartKind::kWarm, 10, 0.1));
  eta.Add(Point(StartKind::kWarm, 10, 0.1));
  EXPECT_EQ(eta.SecondsLeft(), 0.0);
}

TEST(OptionSuggestion, EditDistanceCountsSingleEdits) {
  EXPECT_EQ(EditDistance("alpha", "alpha"), 0);
  EXPECT_EQ(EditDistance("alpah", "alpha"), 2);  // a swap is two substitutions
  EXPECT_EQ(EditDistance("alph", "alpha"), 1);
  EXPECT_EQ(EditDistance("", "out"), 3);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
}

// A hit where the container is set down is the end error showing: the margin ramps out toward
// the rest points, so only the grid is suggested (megamax-load, N 40: 0.30 m into the stack at
// x = 59.77 of 60 without a margin, 0.35 m with 1.5 m; verified on the half-graded grid at
// N 100, which the test below runs).
TEST(NotVerifiedAdvice, AHitAtTheRestPointSuggestsTheGradedGridNotAMargin) {
  stsopt::Scenario scenario = stsopt::PaperScenario(stsopt::kSpatialPhases);
  stsopt::Verification v;
  v.drive.measures.replayed = true;
  v.drive.measures.hits_stack = true;
  v.drive.measures.clearance = -0.003;
  v.drive.measures.clearance_x = 0.995;  // in the last of 100 intervals
  const std::string advice = stsopt::cli::NotVerifiedAdvice(scenario, v, "stsopt solve paper");
  EXPECT_NE(advice.find("stsopt:   stsopt solve paper --phases spatial --intervals 100 --degree 1 --grid graded "
                        "--grading 0.5\n"),
            std::string::npos) << advice;
  EXPECT_EQ(advice.find("--clearance"), std::string::npos) << advice;
  // Mid-travel the margin comes first, twice the depth made round (6 mm -> 1 cm).
  v.drive.measures.clearance_x = 0.9;
  const std::string mid = stsopt::cli::NotVerifiedAdvice(scenario, v, "stsopt solve paper");
  EXPECT_NE(mid.find("stsopt:   stsopt solve paper --phases spatial --intervals 100 --degree 1 --grid uniform "
                     "--clearance 0.01\n"),
            std::string::npos) << mid;
  // The prose is wrapped; a command is printed whole, so that it can be copied.
  for (const std::string& text : {advice, mid}) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("stsopt:   stsopt ", 0) != 0) EXPECT_LE(line.size(), 100u) << line;
  }
}

TEST(NotVerifiedAdvice, AReplayThatDidNotRunSaysSoAndSuggestsNoTuning) {
  stsopt::Verification v;
  v.reason = "the drive replay failed: the state became non-finite at t = 1 s";
  const std::string advice =
      stsopt::cli::NotVerifiedAdvice(stsopt::PaperScenario(stsopt::kSpatialPhases), v, "stsopt solve paper");
  EXPECT_NE(advice.find("could not be run"), std::string::npos) << advice;
  EXPECT_EQ(advice.find("stsopt:   stsopt"), std::string::npos) << advice;
}

}  // namespace

namespace {

using stsopt::SolveProgress;
using stsopt::cli::SolveProgressLine;

// What the line wrote into a memory stream.
class ProgressStream {
 public:
  ProgressStream() : stream_(open_memstream(&buffer_, &size_)) {}
  ~ProgressStream() {
    std::fclose(stream_);
    std::free(buffer_);
  }
  std::FILE* get() { return stream_; }
  std::string text() {
    std::fflush(stream_);
    return std::string(buffer_, size_);
  }

 private:
  char* buffer_ = nullptr;
  size_t size_ = 0;
  std::FILE* stream_;
};

TEST(SolveProgressLine, RedrawsOnATerminalAtMostTenTimesASecond) {
  ProgressStream out;
  SolveProgressLine line(out.get(), true, false);
  line.Update({0, 12.5, 3e-2, 0.0, 0.00});
  line.Update({1, 11.0, 1e-2, 0.0, 0.05});  // too soon after the first
  line.Update({2, 10.0, 4e-3, 0.0, 0.20});
  line.Finish();
  EXPECT_EQ(out.text(),
            "\r\033[Kstsopt solve: iteration 0, objective 12.5, infeasibility 3.0e-02, "
            "0.0 s"
            "\r\033[Kstsopt solve: iteration 2, objective 10, infeasibility 4.0e-03, "
            "0.2 s"
            "\r\033[K");
}

TEST(SolveProgressLine, WarnsOnceWhenTheRegularizationClimbsAndOnlyWarnsInALog) {
  ProgressStream out;
  SolveProgressLine line(out.get(), false, false);
  line.Update({5, 1.0, 1e-3, 1e3, 0.1});  // a healthy solve's inertia correction
  EXPECT_EQ(out.text(), "");
  line.Update({40, 1.0, 1e-3, 3e8, 9.0});
  line.Update({41, 1.0, 1e-3, 1e9, 9.5});
  line.Finish();
  const std::string text = out.text();
  EXPECT_EQ(text.rfind("stsopt: IPOPT struggles: its Hessian regularization reached 3e+08 at "
                       "iteration 40", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  ProgressStream quiet;
  SolveProgressLine silent(quiet.get(), true, true);
  silent.Update({40, 1.0, 1e-3, 3e8, 9.0});
  silent.Finish();
  EXPECT_EQ(quiet.text(), "");
}

}  // namespace
