// The alpha sweep: continuation chains, dominance, trade-offs, and a short
// sweep of the paper problem checked for monotonicity and against cold starts and --jobs 1.

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pareto/continuation_chains.h"
#include "stsopt/io.h"
#include "stsopt/pareto.h"
#include "stsopt/scenario.h"

namespace stsopt {
namespace {

// --- continuation chains ---------------------------------------------------------------------

TEST(ContinuationChains, CoverEveryAlphaOnceAndStepToANeighbour) {
  for (int count : {1, 2, 3, 9, 25, 26, 99}) {
    for (int length : {1, 3, 25, 100}) {
      const std::vector<pareto::Chain> chains = pareto::PlanChains(count, length);
      std::vector<int> seen(count, 0);
      for (const pareto::Chain& chain : chains) {
        ASSERT_FALSE(chain.steps.empty());
        EXPECT_LE(static_cast<int>(chain.steps.size()), length);
        EXPECT_EQ(chain.steps[0].continues_from, -1) << "the first step starts cold";
        for (size_t s = 0; s < chain.steps.size(); ++s) {
          ++seen[chain.steps[s].alpha_index];
          if (s == 0) continue;
          const int from = chain.steps[s].continues_from;
          ASSERT_GE(from, 0);
          ASSERT_LT(from, static_cast<int>(s)) << "continues from a step solved before it";
          // Neighbours in alpha: one index apart.
          EXPECT_EQ(std::abs(chain.steps[from].alpha_index - chain.steps[s].alpha_index), 1);
        }
      }
      for (int i = 0; i < count; ++i) EXPECT_EQ(seen[i], 1) << count << " " << length << " " << i;
      EXPECT_EQ(static_cast<int>(chains.size()), (count + length - 1) / length);
    }
  }
}

TEST(ContinuationChains, StartAtTheMiddleOfEachEvenCut) {
  const std::vector<pareto::Chain> chains = pareto::PlanChains(99, 25);
  ASSERT_EQ(chains.size(), 4u);
  // 99 into 4: 24, 25, 25, 25 alphas; the middles 11, 36, 61, 86.
  const int middles[] = {11, 36, 61, 86};
  for (int c = 0; c < 4; ++c) EXPECT_EQ(chains[c].steps[0].alpha_index, middles[c]);
}

// --- dominance and trade-offs ----------------------------------------------------------------

ParetoPoint Point(double alpha, double time, double energy, bool converged = true) {
  ParetoPoint p;
  p.alpha = alpha;
  p.status = converged ? SolveStatus::kConverged : SolveStatus::kFailed;
  p.final_time = time;
  p.energy_trolley = energy * 0.25;
  p.energy_hoist = energy * 0.75;
  return p;
}

TEST(Dominance, FlagsOnlyPointsBeatenInBothTimeAndEnergy) {
  std::vector<ParetoPoint> points = {
      Point(0.1, 4.0, 0.10), Point(0.2, 3.5, 0.12),
      Point(0.3, 3.6, 0.13),               // beaten by 0.2 in both: a local minimum
      Point(0.4, 3.0, 0.20),
      Point(0.5, 3.0 * (1 + 1e-8), 0.20),  // a tie within the solver's accuracy: not flagged
      Point(0.6, 2.0, 0.05, false),        // failed: beats everything on paper, counts for none
  };
  MarkDominated(&points);
  const std::vector<bool> expected = {false, false, true, false, false, false};
  for (size_t i = 0; i < points.size(); ++i) EXPECT_EQ(points[i].dominated, expected[i]) << i;
}

TEST(Tradeoffs, PercentLessEnergyAndMoreTimeAgainstTheFasterOne) {
  const std::vector<ParetoPoint> points = {Point(0.01, 4.0, 0.10), Point(0.5, 3.0, 0.15),
                                           Point(0.99, 2.5, 0.30), Point(0.7, 1.0, 1.0, false)};
  const std::vector<Tradeoff> tradeoffs = ComputeTradeoffs(points, {0.99, 0.01, 0.5, 0.7});
  ASSERT_EQ(tradeoffs.size(), 3u);  // 0.7 failed: no pair with it
  EXPECT_DOUBLE_EQ(tradeoffs[0].alpha, 0.01);
  EXPECT_DOUBLE_EQ(tradeoffs[0].reference_alpha, 0.5);
  EXPECT_NEAR(tradeoffs[0].energy_saving_percent, 100.0 * (0.15 - 0.10) / 0.15, 1e-12);
  EXPECT_NEAR(tradeoffs[0].time_increase_percent, 100.0 * (4.0 - 3.0) / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(tradeoffs[1].reference_alpha, 0.99);
  EXPECT_DOUBLE_EQ(tradeoffs[2].alpha, 0.5);
  EXPECT_EQ(tradeoffs[2].Sentence(),
            "alpha = 0.50 uses 50.0 % less energy than alpha = 0.99 and takes 20.0 % longer");
}

// tradeoff.md and the summary mark every number that rests on a NOT verified solution.
TEST(Tradeoffs, TheNumbersOfANotVerifiedSolutionAreMarked) {
  ParetoFront front;
  front.scenario = PaperScenario(kSpatialPhases);
  front.points = {Point(0.01, 4.0, 0.10), Point(0.5, 3.0, 0.15), Point(0.99, 2.5, 0.30)};
  for (const ParetoPoint& p : front.points) {
    Solution s;
    s.scenario.alpha = p.alpha;
    s.summary.status = SolveStatus::kConverged;
    s.final_time = p.final_time;
    s.energy_trolley = p.energy_trolley;
    s.energy_hoist = p.energy_hoist;
    front.highlighted.push_back(s);
    Verification v;  // verified: the drive replay ran, clear of the stacks, within the limits
    v.drive.measures.replayed = true;
    v.drive.keeps_limits = true;
    v.resolution = {99, 0.2741, 0.3, 1.099};  // the paper's worst interval at N 100
    front.verifications.push_back(v);
  }
  front.verifications[1].drive.measures.hits_stack = true;  // alpha 0.50
  front.verifications[1].reason = "the drive replay hits a stack";
  front.tradeoffs = ComputeTradeoffs(front.points, {0.01, 0.5, 0.99});
  EXPECT_TRUE(front.not_verified_at(0.5));
  EXPECT_FALSE(front.not_verified_at(0.99));
  ASSERT_EQ(front.NotVerifiedDeepestLast(), std::vector<size_t>{1});
  // Two unverified, the first (alpha 0.01) the deeper: it comes last, for the next step.
  front.verifications[0].drive.measures.clearance = -2e-3;
  front.verifications[1].drive.measures.clearance = -1e-3;
  front.verifications[0].drive.measures.hits_stack = true;
  EXPECT_EQ(front.NotVerifiedDeepestLast(), (std::vector<size_t>{1, 0}));
  front.verifications[0].drive.measures.hits_stack = false;  // verified again, as below
  front.verifications[0].drive.measures.clearance = 0.0;

  const std::string md = TradeoffToMarkdown(front);
  EXPECT_NE(md.find("| 0.50 | 3.0000 * | 0.15 * | 0.0375 * | 0.1125 * | **NOT verified** |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| 0.99 | 2.5000 | 0.3 | 0.075 | 0.225 | verified |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("\\* NOT verified"), std::string::npos) << md;
  EXPECT_NE(md.find("takes 20.0 % longer (alpha 0.50 NOT verified)."), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.01 | 0.99 | 0.2 | 66.7 | 60.0 |"), std::string::npos) << md;  // unmarked
  EXPECT_NE(md.find("| 0.50 | 0.99 | 0.15 * | 50.0 * | 20.0 * |"), std::string::npos) << md;

  const std::string report = front.Report();
  EXPECT_NE(report.find("the plan's numbers, NOT verified"), std::string::npos) << report;
  EXPECT_NE(report.find("longer (alpha 0.50 NOT verified)"), std::string::npos) << report;
}

// A lowering transfer regenerates more than it uses: every energy is negative. The numbers are
// those of the paper scenario lowered from depth 0.2 to 0.4 at N 20 (issue 15): alpha 0.20
// uses less energy than 0.50 (-0.8046 J < -0.7531 J).
TEST(Tradeoffs, NegativeEnergiesSayLessForTheLowerEnergyRelativeToItsMagnitude) {
  const std::vector<ParetoPoint> points = {Point(0.2, 3.0231, -0.8046), Point(0.5, 2.9384, -0.7531),
                                           Point(0.9, 2.9022, -0.6351)};
  const std::vector<Tradeoff> tradeoffs = ComputeTradeoffs(points, {0.2, 0.5, 0.9});
  ASSERT_EQ(tradeoffs.size(), 3u);
  EXPECT_NEAR(tradeoffs[0].energy_saving, -0.7531 - -0.8046, 1e-12);
  EXPECT_NEAR(tradeoffs[0].energy_saving_percent, 100.0 * 0.0515 / 0.7531, 1e-9);
  EXPECT_EQ(tradeoffs[0].Sentence(),
            "alpha = 0.20 uses 6.8 % less energy than alpha = 0.50 and takes 2.9 % longer");
  EXPECT_EQ(tradeoffs[1].Sentence(),
            "alpha = 0.20 uses 26.7 % less energy than alpha = 0.90 and takes 4.2 % longer");
  // Mixed signs: 0.1 J against -0.1 J is 0.2 J more, 200 % of |E_ref|.
  const std::vector<Tradeoff> mixed =
      ComputeTradeoffs({Point(0.1, 4.0, 0.1), Point(0.9, 2.0, -0.1)}, {0.1, 0.9});
  ASSERT_EQ(mixed.size(), 1u);
  EXPECT_EQ(mixed[0].Sentence(),
            "alpha = 0.10 uses 200.0 % more energy than alpha = 0.90 and takes 100.0 % longer");
  // A reference of exactly 0 J has no percentage: the difference in joules instead.
  const std::vector<Tradeoff> zero =
      ComputeTradeoffs({Point(0.1, 4.0, -0.25), Point(0.9, 2.0, 0.0)}, {0.1, 0.9});
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero[0].Sentence(),
            "alpha = 0.10 uses 0.25 J less energy than alpha = 0.90 and takes 100.0 % longer");
}

TEST(Tradeoffs, AZeroReferenceAtCraneScaleSaysTheDifferenceInKilowattHours) {
  const std::vector<Tradeoff> zero =
      ComputeTradeoffs({Point(0.1, 40.0, -7.2e6), Point(0.9, 20.0, 0.0)}, {0.1, 0.9});
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero[0].Sentence(),
            "alpha = 0.10 uses 2 kWh less energy than alpha = 0.90 and takes 100.0 % longer");
}

TEST(DefaultHighlights, TheEndsAndTheMiddleOfTheAlphasGiven) {
  EXPECT_EQ(DefaultHighlights(DefaultParetoAlphas()), (std::vector<double>{0.01, 0.5, 0.99}));
  EXPECT_EQ(DefaultHighlights({0.5, 0.3}), (std::vector<double>{0.3, 0.5}));
  EXPECT_EQ(DefaultHighlights({0.3}), (std::vector<double>{0.3}));
  EXPECT_EQ(DefaultHighlights({0.9, 0.1, 0.5, 0.7, 0.3}), (std::vector<double>{0.1, 0.5, 0.9}));
  EXPECT_EQ(DefaultHighlights({0.2, 0.4, 0.6, 0.8}), (std::vector<double>{0.2, 0.4, 0.8}));
  EXPECT_TRUE(DefaultHighlights({}).empty());
  // Whatever the alphas, the defaults are valid highlights of them.
  ParetoOptions options;
  options.alphas = {0.3, 0.5};
  options.highlight = DefaultHighlights(options.alphas);
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
}

TEST(Dominance, NegativeEnergiesUseTheMagnitudeForTheMargin) {
  std::vector<ParetoPoint> points = {
      Point(0.1, 3.0, -0.8),
      // Faster, and 1e-7 (relative) MORE energy: a tie, it must not dominate 0.1. The old
      // margin E * (1 - 1e-6) moved the threshold up for negative E and flagged 0.1.
      Point(0.2, 2.9, -0.8 * (1 - 1e-7)),
      Point(0.3, 2.85, -0.7),
      Point(0.4, 3.1, -0.8 * (1 - 1e-5)),  // slower and more energy than 0.1: dominated
      // Energies at 0 J: 1e-20 J less is below any accuracy (the margin's floor), no dominance.
      Point(0.5, 2.5, -1e-20), Point(0.6, 2.6, 0.0),
  };
  MarkDominated(&points);
  const std::vector<bool> expected = {false, false, false, true, false, false};
  for (size_t i = 0; i < points.size(); ++i) EXPECT_EQ(points[i].dominated, expected[i]) << i;
}

TEST(AlphaLabels, TwoDecimalsUnlessMoreAreNeeded) {
  EXPECT_EQ(AlphaLabel(0.5), "0.50");
  EXPECT_EQ(AlphaLabel(0.01), "0.01");
  EXPECT_EQ(AlphaLabel(1.0), "1.00");
  EXPECT_EQ(AlphaLabel(0.505), "0.505");
  EXPECT_EQ(AlphaLabel(0.01 + 6 * 0.01), "0.07");
}

TEST(ParetoOptionsValidation, NamesTheField) {
  struct Case {
    void (*change)(ParetoOptions&);
    const char* field;
  };
  const Case cases[] = {
      {[](ParetoOptions& o) { o.alphas.clear(); }, "alphas"},
      {[](ParetoOptions& o) { o.alphas = {0.0, 0.5}; }, "alphas"},
      {[](ParetoOptions& o) { o.alphas = {0.5, 1.5}; }, "alphas"},
      {[](ParetoOptions& o) { o.alphas = {0.5, NAN}; }, "alphas"},
      {[](ParetoOptions& o) { o.alphas = {0.5, 0.5}; }, "alphas"},
      {[](ParetoOptions& o) { o.highlight = {0.555}; }, "highlight"},
      {[](ParetoOptions& o) { o.highlight = {0.5, 0.5}; }, "highlight"},
      {[](ParetoOptions& o) { o.jobs = 0; }, "jobs"},
      {[](ParetoOptions& o) { o.chain_length = 0; }, "chain_length"},
      {[](ParetoOptions& o) { o.warm_max_iterations = 0; }, "warm_max_iterations"},
      {[](ParetoOptions& o) { o.solve.tolerance = -1; }, "solve.tolerance"},
  };
  for (const Case& c : cases) {
    ParetoOptions options;
    EXPECT_TRUE(options.IsValid(nullptr));
    c.change(options);
    std::string error;
    EXPECT_FALSE(options.IsValid(&error)) << c.field;
    EXPECT_EQ(error.rfind(c.field, 0), 0u) << "'" << error << "' should start with " << c.field;
  }
}

// --- a short sweep of the paper problem ------------------------------------------------------

// Nine alphas on a coarse grid, cut into three chains so that two workers share them.
ParetoOptions ShortSweep() {
  ParetoOptions options;
  options.alphas = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  options.highlight = {0.1, 0.5, 0.9};
  options.chain_length = 3;
  return options;
}

Scenario CoarsePaper() {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 40;
  return scenario;
}

TEST(ParetoSweep, ConvergesEverywhereAndTradesTimeForEnergyMonotonically) {
  ParetoOptions options = ShortSweep();
  int calls = 0;
  options.progress = [&](const ParetoPoint&, int done, int total) {
    EXPECT_EQ(done, ++calls);
    EXPECT_EQ(total, 9);
  };
  std::string error;
  const ParetoFront front = SweepParetoFront(CoarsePaper(), options, &error);
  ASSERT_EQ(front.points.size(), 9u) << error;
  EXPECT_EQ(calls, 9);
  EXPECT_EQ(front.chains, 3);
  for (const ParetoPoint& p : front.points) {
    EXPECT_TRUE(p.converged()) << p.alpha << " " << p.message;
    // alpha t + (1 - alpha) E is the objective the solver reports.
    EXPECT_NEAR(p.objective, p.alpha * p.final_time + (1 - p.alpha) * p.energy_total(), 1e-9);
  }
  // Over the non-dominated points: more weight on time, never slower, never cheaper.
  const ParetoPoint* previous = nullptr;
  for (const ParetoPoint& p : front.points) {
    if (p.dominated) continue;
    if (previous != nullptr) {
      EXPECT_LE(p.final_time, previous->final_time * (1 + 1e-7)) << p.alpha;
      EXPECT_GE(p.energy_total(), previous->energy_total() * (1 - 1e-7)) << p.alpha;
    }
    previous = &p;
  }
  // Highlighted solutions in the asked order, complete, and the same numbers as their points.
  ASSERT_EQ(front.highlighted.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const Solution& s = front.highlighted[i];
    EXPECT_DOUBLE_EQ(s.scenario.alpha, options.highlight[i]);
    EXPECT_TRUE(s.summary.converged());
    EXPECT_EQ(s.trajectory.size(), 2u * 40 + 1);
    const ParetoPoint& p = front.points[std::lround(options.highlight[i] * 10) - 1];
    EXPECT_DOUBLE_EQ(s.final_time, p.final_time);
    EXPECT_DOUBLE_EQ(s.energy_total(), p.energy_total());
    EXPECT_DOUBLE_EQ(s.trajectory.back().t, s.final_time);
  }
  EXPECT_EQ(front.tradeoffs.size(), 3u);
}

TEST(ParetoSweep, WarmAndColdStartsFindTheSameFront) {
  ParetoOptions warm = ShortSweep();
  ParetoOptions cold = ShortSweep();
  cold.continuation = false;
  const ParetoFront a = SweepParetoFront(CoarsePaper(), warm);
  const ParetoFront b = SweepParetoFront(CoarsePaper(), cold);
  ASSERT_EQ(a.points.size(), 9u);
  ASSERT_EQ(b.points.size(), 9u);
  int warm_starts = 0, compared = 0;
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(b.points[i].start, StartKind::kCold);
    warm_starts += a.points[i].start == StartKind::kWarm;
    if (!a.points[i].converged() || !b.points[i].converged()) continue;
    ++compared;
    EXPECT_NEAR(a.points[i].objective, b.points[i].objective,
                1e-6 * std::fabs(b.points[i].objective))
        << "alpha " << a.points[i].alpha;
  }
  EXPECT_EQ(compared, 9);
  EXPECT_EQ(warm_starts, 6);  // three chains, each with one cold start
}

TEST(ParetoSweep, TwoWorkerProcessesGiveExactlyTheFrontOfOne) {
  ParetoOptions one = ShortSweep();
  ParetoOptions two = ShortSweep();
  two.jobs = 2;
  const ParetoFront a = SweepParetoFront(CoarsePaper(), one);
  const ParetoFront b = SweepParetoFront(CoarsePaper(), two);
  EXPECT_EQ(a.jobs, 1);
  EXPECT_EQ(b.jobs, 2);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    const ParetoPoint &p = a.points[i], &q = b.points[i];
    EXPECT_EQ(p.alpha, q.alpha);
    EXPECT_EQ(p.status, q.status);
    EXPECT_EQ(p.start, q.start);
    EXPECT_EQ(p.iterations, q.iterations);
    // Bit for bit: the same computation, only in another process.
    EXPECT_EQ(p.objective, q.objective) << p.alpha;
    EXPECT_EQ(p.final_time, q.final_time) << p.alpha;
    EXPECT_EQ(p.energy_trolley, q.energy_trolley) << p.alpha;
    EXPECT_EQ(p.energy_hoist, q.energy_hoist) << p.alpha;
  }
  ASSERT_EQ(a.highlighted.size(), b.highlighted.size());
  for (size_t i = 0; i < a.highlighted.size(); ++i) {
    ASSERT_EQ(a.highlighted[i].trajectory.size(), b.highlighted[i].trajectory.size());
    for (size_t k = 0; k < a.highlighted[i].trajectory.size(); ++k) {
      EXPECT_EQ(a.highlighted[i].trajectory[k].y_p, b.highlighted[i].trajectory[k].y_p);
      EXPECT_EQ(a.highlighted[i].trajectory[k].F_H, b.highlighted[i].trajectory[k].F_H);
    }
    EXPECT_EQ(a.highlighted[i].iterate.x, b.highlighted[i].iterate.x);
  }
}

TEST(ParetoSweep, InvalidInputGivesNoPointsAndSaysWhy) {
  ParetoOptions options = ShortSweep();
  options.jobs = 0;
  std::string error;
  EXPECT_TRUE(SweepParetoFront(CoarsePaper(), options, &error).points.empty());
  EXPECT_EQ(error.rfind("jobs", 0), 0u) << error;
  Scenario bad = CoarsePaper();
  bad.discretization.intervals = 1;
  EXPECT_TRUE(SweepParetoFront(bad, ShortSweep(), &error).points.empty());
  EXPECT_NE(error.find("intervals"), std::string::npos) << error;
}

}  // namespace
}  // namespace stsopt
