// The verification report says, beside the verdict, what the verdict does not decide: the end
// speed, the sway bound, and the plan's energy against the drive replay's.
#include <string>

#include <gtest/gtest.h>

#include "stsopt/verify.h"

namespace stsopt {
namespace {

// The paper at N 100 as the README's verification example gives it.
Verification PaperAtN100() {
  Verification v;
  v.open_loop.replayed = true;
  v.epigraph_energy = 0.19472;
  ReplayMeasures& m = v.drive.measures;
  m.replayed = true;
  m.end_speed_error = 0.03998;
  m.sway_violation = 0.01754;
  m.energy = 0.19214;
  m.clearance = -0.0018;
  m.hits_stack = true;
  v.drive.keeps_limits = true;
  v.resolution = {99, 0.2741, 0.3, 1.099};  // 0.249 periods in the last interval
  v.objective_gap = 0.00087;
  v.reason = "the drive replay hits a stack: 1.8 mm inside at x_p = 0.9000 m (t = 2.127 s)";
  return v;
}

TEST(VerificationReport, StatesWhatTheVerdictDoesNotDecide) {
  const std::string report = VerificationReport(PaperAtN100());
  EXPECT_NE(report.find("NOT verified"), std::string::npos) << report;
  EXPECT_NE(report.find("  why               the drive replay hits a stack"), std::string::npos)
      << report;
  EXPECT_NE(report.find("end speed 40.0 mm/s"), std::string::npos) << report;
  EXPECT_NE(report.find("sway up to 17.5 mrad beyond limits.sway_angle"), std::string::npos)
      << report;
  // (0.19214 - 0.19472) / 0.19472 = -1.32 %.
  EXPECT_NE(report.find("energy 0.1921 J in the drive replay against 0.1947 J planned (-1.3 %)"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("the plan resolves the sway (0.249 periods in its worst interval, at "
                        "most 1)"), std::string::npos) << report;
  EXPECT_NE(report.find("objective (0.087 %, at most 5 %)"), std::string::npos) << report;
}

TEST(VerificationReport, ASwayWithinItsBoundAndCraneScaleEnergies) {
  Verification v = PaperAtN100();
  v.drive.measures.sway_violation = 0.0;
  v.drive.measures.hits_stack = false;
  v.reason.clear();
  v.epigraph_energy = 3.6e6 * 1.25;
  v.drive.measures.energy = 3.6e6 * 1.30;
  const std::string report = VerificationReport(v);
  EXPECT_NE(report.find("Verification        verified"), std::string::npos) << report;
  EXPECT_NE(report.find("sway within limits.sway_angle"), std::string::npos) << report;
  EXPECT_NE(report.find("energy 1.3 kWh in the drive replay against 1.25 kWh planned (+4.0 %)"),
            std::string::npos)
      << report;
}

}  // namespace
}  // namespace stsopt
