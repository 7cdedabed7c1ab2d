#include "io/verification_json.h"

#include <array>

namespace stsopt::io {
namespace {

using Ordered = nlohmann::ordered_json;  // keeps the documented field order

// Verification::collocation_defect's order, named as the trajectory columns are.
constexpr const char* kDefectStates[] = {"t", "dx_p", "y_p", "dy_p", "l",
                                         "dl", "theta", "dtheta", "E_T", "E_H"};
static_assert(sizeof(kDefectStates) / sizeof(kDefectStates[0]) ==
                  std::tuple_size<decltype(Verification::collocation_defect)>::value,
              "one name per collocation defect");

Ordered ByDrive(const std::array<double, 2>& energy) {
  return {{"trolley", energy[0]}, {"hoist", energy[1]}, {"total", energy[0] + energy[1]}};
}

Ordered Pair(const std::array<double, 2>& value) {
  return {{"trolley", value[0]}, {"hoist", value[1]}};
}

Ordered DeviationJson(const PlanDeviation& d) {
  return {{"trolley_speed", d.trolley_speed}, {"rope_speed", d.rope_speed},
          {"trolley_position", d.trolley_position}, {"rope", d.rope},
          {"payload_position", d.payload_position}, {"payload_depth", d.payload_depth}};
}

// One replay, in the same fields for both; null when it did not run.
Ordered MeasuresJson(const ReplayMeasures& m) {
  if (!m.replayed) return nullptr;
  Ordered json;
  json["steps"] = m.steps;
  json["hits_stack"] = m.hits_stack;
  json["final_time"] = m.final_time;
  json["end_error"] = {{"position", m.end_position_error}, {"speed", m.end_speed_error},
                       {"depth", m.end_depth_error}, {"depth_rate", m.end_depth_rate_error},
                       {"rope", m.end_rope_error}, {"rope_rate", m.end_rope_rate_error},
                       {"sway", m.end_sway_error}, {"sway_rate", m.end_sway_rate_error}};
  json["clearance"] = {{"min", m.clearance}, {"x", m.clearance_x}, {"t", m.clearance_t}};
  json["bound_violation"] = {{"rope", m.rope_violation}, {"sway", m.sway_violation},
                             {"min_depth", m.min_depth_violation}};
  json["deviation"] = DeviationJson(m.deviation);
  json["energy"] = ByDrive(m.energy_by_drive);
  if (m.has_storage) {
    json["storage"] = {{"energy", m.storage_energy},
                       {"lowest_charge", m.lowest_charge},
                       {"highest_charge", m.highest_charge}};
  }
  return json;
}

Ordered DriveReplayJson(const DriveReplayCheck& drive) {
  const SpeedLoops& loops = drive.loops;
  Ordered json;
  json["replayed"] = drive.measures.replayed;
  json["failure"] = drive.failure;
  json["speed_loop_bandwidth"] = loops.bandwidth;
  json["effective_mass"] = Pair(loops.effective_mass);
  json["proportional_gain"] = Pair(loops.proportional);
  json["integral_gain"] = Pair(loops.integral);
  json["keeps_limits"] = drive.keeps_limits;
  const bool ran = drive.measures.replayed;
  json["force_beyond_plan"] = ran ? Pair(drive.force_beyond_plan) : Ordered(nullptr);
  json["clipped"] = ran ? Ordered({{"trolley", drive.clipped[0]}, {"hoist", drive.clipped[1]}})
                        : Ordered(nullptr);
  const Ordered measures = MeasuresJson(drive.measures);
  if (measures.is_object())
    for (const auto& item : measures.items()) json[item.key()] = item.value();
  return json;
}

}  // namespace

Ordered VerificationJson(const Verification& v) {
  const auto replay_only = [&](Ordered value) {
    return v.open_loop.replayed ? value : Ordered(nullptr);
  };
  Ordered defects;
  for (size_t i = 0; i < v.collocation_defect.size(); ++i)
    defects[kDefectStates[i]] = v.collocation_defect[i];

  Ordered json;
  json["verified"] = v.verified();
  json["reason"] = v.reason;
  json["decided_by"] = "drive_replay";
  const PlanResolution& r = v.resolution;
  json["resolution"] = {{"resolved", r.resolved()}, {"interval", r.interval},
                        {"duration", r.duration}, {"rope", r.rope}, {"period", r.period},
                        {"periods", r.periods()}, {"max_periods", kMaxPeriodsPerInterval}};
  json["objective_gap"] = {{"value", v.objective_gap}, {"max", kMaxObjectiveGap}};
  json["drive_replay"] = DriveReplayJson(v.drive);
  json["open_loop"] = MeasuresJson(v.open_loop);
  // The open-loop replay again, as files before the drive replay had it at the top level.
  json["replayed"] = v.open_loop.replayed;
  json["replay_steps"] = v.open_loop.steps;
  json["hits_stack"] = v.open_loop.hits_stack;
  json["final_time"] = replay_only(v.open_loop.final_time);
  json["end_error"] = replay_only({{"position", v.open_loop.end_position_error},
                                   {"speed", v.open_loop.end_speed_error},
                                   {"depth", v.open_loop.end_depth_error},
                                   {"depth_rate", v.open_loop.end_depth_rate_error},
                                   {"rope", v.open_loop.end_rope_error},
                                   {"rope_rate", v.open_loop.end_rope_rate_error},
                                   {"sway", v.open_loop.end_sway_error},
                                   {"sway_rate", v.open_loop.end_sway_rate_error}});
  json["replay_clearance"] = replay_only({{"min", v.open_loop.clearance},
                                          {"x", v.open_loop.clearance_x},
                                          {"t", v.open_loop.clearance_t}});
  json["polynomial_clearance"] = {{"min", v.polynomial_clearance},
                                  {"x", v.polynomial_clearance_x}};
  json["bound_violation"] = replay_only({{"rope", v.open_loop.rope_violation},
                                         {"sway", v.open_loop.sway_violation},
                                         {"min_depth", v.open_loop.min_depth_violation}});
  json["energy"] = {{"epigraph", v.epigraph_energy},
                    {"polynomial", ByDrive(v.polynomial_energy_by_drive)},
                    {"replay", replay_only(ByDrive(v.open_loop.energy_by_drive))}};
  json["collocation_defect"] = {{"max", v.max_collocation_defect},
                                {"by_state", std::move(defects)}};
  return json;
}

}  // namespace stsopt::io
