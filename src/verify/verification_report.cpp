// The verification as the text `solve` and `verify` print.
#include <algorithm>
#include <cmath>
#include <string>

#include "stsopt/verify.h"
#include "util/format.h"
#include "util/human_units.h"

namespace stsopt {

using util::Format;

namespace {

std::string EndErrorLines(const ReplayMeasures& m) {
  return Format("    end error       x_p %+.2f mm, speed %+.2f mm/s, depth %+.2f mm, rope %+.2f "
                "mm\n"
                "                    sway %+.2f mrad, sway rate %+.2f mrad/s, depth rate %+.2f "
                "mm/s, rope rate %+.2f mm/s\n",
                1e3 * m.end_position_error, 1e3 * m.end_speed_error, 1e3 * m.end_depth_error,
                1e3 * m.end_rope_error, 1e3 * m.end_sway_error, 1e3 * m.end_sway_rate_error,
                1e3 * m.end_depth_rate_error, 1e3 * m.end_rope_rate_error);
}

std::string ReplayLines(const ReplayMeasures& m) {
  const PlanDeviation& d = m.deviation;
  return EndErrorLines(m) +
         Format("    clearance       %+.2f mm at x_p = %.4f m (t = %.3f s)\n", 1e3 * m.clearance,
                m.clearance_x, m.clearance_t) +
         Format("    off the plan    trolley speed %.2f mm/s, rope speed %.2f mm/s, trolley "
                "%.2f mm, rope %.2f mm, payload x_p %.2f mm, depth %.2f mm\n",
                1e3 * d.trolley_speed, 1e3 * d.rope_speed, 1e3 * d.trolley_position,
                1e3 * d.rope, 1e3 * d.payload_position, 1e3 * d.payload_depth) +
         Format("    bound violation rope %.2f mm, sway %.2f mrad, min depth %.2f mm\n",
                1e3 * m.rope_violation, 1e3 * m.sway_violation, 1e3 * m.min_depth_violation);
}

// What the verdict does not cover, beside it: how the crane arrives, the sway bound, and what
// the energy the plan promises becomes when the drives carry it out.
std::string NotDecidedOn(const Verification& v) {
  const ReplayMeasures& m = v.drive.measures;
  const std::string sway =
      m.sway_violation > 0
          ? Format("sway up to %.1f mrad beyond limits.sway_angle", 1e3 * m.sway_violation)
          : std::string("sway within limits.sway_angle");
  const util::Unit unit =
      util::EnergyUnitFor(std::max(std::fabs(v.epigraph_energy), std::fabs(m.energy)));
  const std::string change =
      v.epigraph_energy != 0.0
          ? Format(" (%+.1f %%)", 100.0 * (m.energy - v.epigraph_energy) /
                                      std::fabs(v.epigraph_energy))
          : std::string();
  return Format("  not decided on    end speed %.1f mm/s (the target is at rest)\n"
                "                    %s\n"
                "                    energy %s in the drive replay against %s planned%s\n",
                1e3 * std::fabs(m.end_speed_error), sway.c_str(),
                util::FormatIn(m.energy, unit).c_str(),
                util::FormatIn(v.epigraph_energy, unit).c_str(), change.c_str());
}

}  // namespace

std::string VerificationReport(const Verification& v) {
  std::string r;
  const DriveReplayCheck& drive = v.drive;
  const ReplayMeasures& m = drive.measures;
  if (!m.replayed && !v.open_loop.replayed)
    return "Verification        not replayed: " + v.reason + "\n";
  r += Format("Verification        %s (decided by the drive replay)\n",
              v.verified() ? "verified" : "NOT verified");
  if (!v.reason.empty()) r += "  why               " + v.reason + "\n";
  r += Format("  decided on        the plan resolves the sway (%.3g periods in its worst interval, "
              "at most %g);\n"
              "                    the drive replay runs to the end, clears every stack, keeps\n"
              "                    limits.rope_length and limits.min_depth, and bears out the\n"
              "                    objective (%s, at most %g %%)\n",
              v.resolution.periods(), kMaxPeriodsPerInterval,
              m.replayed ? Format("%.2g %%", 100.0 * v.objective_gap).c_str() : "not replayed",
              100.0 * kMaxObjectiveGap);
  if (m.replayed) r += NotDecidedOn(v);
  if (m.replayed) {
    r += Format("  drive replay      speed loops %.3g rad/s, to t = %.4f s, %d steps, clearance "
                "%+.2f mm\n",
                drive.loops.bandwidth, m.final_time, m.steps, 1e3 * m.clearance);
    r += ReplayLines(m);
    r += Format("    force           beyond the plan: trolley %.4g N%s, hoist %.4g N%s\n",
                drive.force_beyond_plan[0], drive.clipped[0] ? " (clipped at its limit)" : "",
                drive.force_beyond_plan[1], drive.clipped[1] ? " (clipped at its limit)" : "");
    r += Format("    energy          %.5f J\n", m.energy);
  } else {
    r += "  drive replay      not run: " + (drive.failure.empty() ? v.reason : drive.failure) +
         "\n";
  }
  if (v.open_loop.replayed) {
    r += Format(
        "  open-loop replay  planned forces alone, to t = %.4f s, %d steps, clearance "
        "%+.2f mm%s\n",
        v.open_loop.final_time, v.open_loop.steps, 1e3 * v.open_loop.clearance,
        v.open_loop.hits_stack ? " (hits a stack)" : "");
    r += ReplayLines(v.open_loop);
    r += Format("    energy          %.5f J\n", v.open_loop.energy);
  } else {
    r += "  open-loop replay  did not run: " + v.open_loop_failure + "\n";
  }
  const double overestimate =
      v.polynomial_energy != 0.0 ? 100.0 * (v.epigraph_energy / v.polynomial_energy - 1.0) : 0.0;
  r += Format("  collocation       polynomial clearance %+.2f mm at x_p = %.4f m, largest "
              "defect %.2e\n",
              1e3 * v.polynomial_clearance, v.polynomial_clearance_x, v.max_collocation_defect);
  r += Format("  energy            epigraph %.5f J, along the collocation states %.5f J "
              "(epigraph %+.3f %%)\n",
              v.epigraph_energy, v.polynomial_energy, overestimate);
  return r;
}

}  // namespace stsopt
