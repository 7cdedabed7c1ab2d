// The rate target's bisection (src/bay/target_rate.h): its alphas are short decimals inside the
// bracket, so the files spell exactly the alpha solved; and summary.md's target sentence gives
// rates as the table's, to two decimals rounded down.
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bay/target_rate.h"
#include "stsopt/plan.h"
#include "util/format.h"

namespace stsopt {
namespace {

PlanTotals Complete(double alpha, double moves_per_hour, double energy) {
  PlanTotals t;
  t.alpha = alpha;
  t.legs = t.converged = 1;
  t.moves_per_hour = moves_per_hour;
  t.energy = t.energy_per_move = energy;
  return t;
}

TEST(TargetRate, BisectedAlphasAreTheShortestDecimalInTheBracketsMiddleHalf) {
  // 0.5 + 0.8 rounds up, 0.65 reads as 0.65; deeper brackets stay short and inside.
  double lower = 0.5, upper = 0.8;
  for (int step = 0; step < 8; ++step) {
    const double alpha = bay::ShortAlphaInside(lower, upper);
    const double quarter = 0.25 * (upper - lower);
    EXPECT_GE(alpha, lower + quarter) << step;
    EXPECT_LE(alpha, upper - quarter) << step;
    // The shortest decimal spelling reads back as the same double.
    const std::string spelled = util::ExactNumber(alpha);
    EXPECT_EQ(std::strtod(spelled.c_str(), nullptr), alpha);
    EXPECT_LE(spelled.size(), 2 + 6u) << spelled;  // "0." and at most 6 decimals
    upper = alpha;  // bisect toward the lower end, as a target just above 0.5's rate would
  }
  EXPECT_EQ(bay::ShortAlphaInside(0.5, 0.8), 0.7);   // 0.65 rounds to 0.7, inside [0.575, 0.725]
  EXPECT_EQ(bay::ShortAlphaInside(0.5, 0.9), 0.7);
  EXPECT_EQ(bay::ShortAlphaInside(0.6, 0.7), 0.65);
  EXPECT_EQ(util::ExactNumber(bay::ShortAlphaInside(0.6, 0.7)), "0.65");
}

TEST(TargetRate, NextAlphaIsSnappedInsideTheBracketingPair) {
  const std::vector<PlanTotals> totals = {Complete(0.3, 100.0, 1.0), Complete(0.6, 120.0, 2.0),
                                          Complete(0.7, 130.0, 3.0)};
  const auto alpha = bay::NextTargetAlpha(totals, 125.0);
  ASSERT_TRUE(alpha.has_value());
  EXPECT_EQ(*alpha, 0.65);
  EXPECT_FALSE(bay::NextTargetAlpha(totals, 90.0).has_value());   // every alpha meets it
  EXPECT_FALSE(bay::NextTargetAlpha(totals, 140.0).has_value());  // none does
}

// 128.996 moves per hour against a target of 129: rounded to nearest it would read "129.00".
TEST(TargetRate, SummarySentenceUsesTheTablesTwoDecimals) {
  BayPlan plan;
  plan.bay = "b";
  plan.moves = 1;
  plan.alphas = {0.5, 0.9};
  plan.totals = {Complete(0.5, 128.996, 1.0), Complete(0.9, 129.004, 2.0)};
  plan.target = bay::ChooseTarget(plan.totals, 129.0);
  ASSERT_TRUE(plan.target->met);
  EXPECT_EQ(plan.target->alpha, 0.9);
  const std::string summary = PlanSummaryMarkdown(plan);
  EXPECT_NE(summary.find("Target 129.00 moves per hour: alpha 0.90 is the cheapest plan that "
                         "meets it, 129.00 moves per hour"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("| 0.50 | 128.99 |"), std::string::npos) << summary;  // rounded down
  EXPECT_NE(summary.find("| 0.90 | 129.00 |"), std::string::npos) << summary;
  plan.totals = {Complete(0.5, 128.98, 1.0)};
  plan.alphas = {0.5};
  plan.target = bay::ChooseTarget(plan.totals, 129.0);
  EXPECT_FALSE(plan.target->met);
  EXPECT_NE(PlanSummaryMarkdown(plan).find("| 0.50 | 128.98 |"), std::string::npos);
}

}  // namespace
}  // namespace stsopt
