// The verification's checks of a plan against itself: its intervals against the sway period
// (closed form 2 pi sqrt(l / g)), and its objective against the drive replay's energy.
#include <cmath>

#include <gtest/gtest.h>

#include "stsopt/verify.h"

namespace stsopt {
namespace {

constexpr double kGravity = 9.81;
// The rope whose sway period is exactly one second.
const double kOneSecondRope = kGravity / (4.0 * M_PI * M_PI);

TEST(PlanResolution, CountsEachIntervalsPeriodsAtItsShorterRope) {
  // Interval 0: 0.5 s at 1 s period; 1: 1.2 s on a rope 4x as long (period 2 s); 2: 0.3 s.
  const std::vector<double> times = {0.0, 0.5, 1.7, 2.0};
  const double l = kOneSecondRope;
  const PlanResolution r = ResolutionOf(times, {{l, 4 * l}, {4 * l, 4 * l}, {l, l}}, kGravity);
  EXPECT_EQ(r.interval, 1);
  EXPECT_NEAR(r.duration, 1.2, 1e-12);
  EXPECT_NEAR(r.period, 2.0, 1e-12);
  EXPECT_NEAR(r.periods(), 0.6, 1e-12);
  EXPECT_TRUE(r.resolved());
}

TEST(PlanResolution, AnIntervalLongerThanAPeriodIsNotResolved) {
  const double l = kOneSecondRope;
  // 1.5 s between a 1 s and a 2 s rope: the shorter rope decides (1.5 periods, not 0.75).
  const PlanResolution r = ResolutionOf({0.0, 0.2, 1.7}, {{l, l}, {l, 4 * l}}, kGravity);
  EXPECT_EQ(r.interval, 1);
  EXPECT_NEAR(r.rope, l, 1e-15);
  EXPECT_NEAR(r.periods(), 1.5, 1e-12);
  EXPECT_FALSE(r.resolved());
  // Exactly one period still resolves it (the bound is kMaxPeriodsPerInterval = 1).
  EXPECT_TRUE(ResolutionOf({0.0, 1.0}, {{l, l}}, kGravity).resolved());
}

TEST(PlanResolution, NothingMeasuredIsNotResolved) {
  EXPECT_FALSE(PlanResolution{}.resolved());
  EXPECT_FALSE(ResolutionOf({0.0, 1.0}, {}, kGravity).resolved());  // sizes do not match
}

TEST(ObjectiveGap, IsTheEnergyTermsChangeOverTheObjectivesSize) {
  Scenario scenario;
  scenario.alpha = 0.25;
  scenario.objective.time_scale = 60.0;
  scenario.objective.energy_scale = 3.6e6;
  // Terms: 0.25 x 30 / 60 = 0.125 and 0.75 x |-7.2e6| / 3.6e6 = 1.5; the replay's 1.8e6 J
  // more is 0.75 x 0.5 = 0.375 of the energy term: 0.375 / 1.625.
  EXPECT_NEAR(ObjectiveGap(scenario, 30.0, -7.2e6, -5.4e6), 0.375 / 1.625, 1e-12);
  scenario.alpha = 1.0;  // time only: the energy claims nothing
  EXPECT_EQ(ObjectiveGap(scenario, 30.0, -7.2e6, -5.4e6), 0.0);
}

// A plan the drive replay bears out in every other respect.
Verification ClearDriveReplay() {
  Verification v;
  v.drive.measures.replayed = true;
  v.drive.keeps_limits = true;
  v.resolution = ResolutionOf({0.0, 0.5}, {{kOneSecondRope, kOneSecondRope}}, kGravity);
  return v;
}

TEST(Verification, AnUnderResolvedPlanOrAMissedObjectiveIsNotVerified) {
  EXPECT_TRUE(ClearDriveReplay().verified());
  Verification slow = ClearDriveReplay();
  slow.resolution.duration = 2.0;  // two periods in one interval
  EXPECT_FALSE(slow.verified());
  Verification off = ClearDriveReplay();
  off.objective_gap = 0.051;
  EXPECT_FALSE(off.verified());
}

}  // namespace
}  // namespace stsopt
