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

}  // namespace

Ordered VerificationJson(const Verification& v) {
  const auto replay_only = [&](Ordered value) { return v.replayed ? value : Ordered(nullptr); };
  Ordered defects;
  for (size_t i = 0; i < v.collocation_defect.size(); ++i)
    defects[kDefectStates[i]] = v.collocation_defect[i];

  Ordered json;
  json["verified"] = v.verified();
  json["reason"] = v.reason;
  json["replayed"] = v.replayed;
  json["replay_steps"] = v.replay_steps;
  json["hits_stack"] = v.hits_stack;
  json["final_time"] = replay_only(v.final_time);
  json["end_error"] = replay_only({{"position", v.end_position_error},
                                   {"speed", v.end_speed_error},
                                   {"depth", v.end_depth_error},
                                   {"depth_rate", v.end_depth_rate_error},
                                   {"rope", v.end_rope_error},
                                   {"rope_rate", v.end_rope_rate_error},
                                   {"sway", v.end_sway_error},
                                   {"sway_rate", v.end_sway_rate_error}});
  json["replay_clearance"] = replay_only(
      {{"min", v.replay_clearance}, {"x", v.replay_clearance_x}, {"t", v.replay_clearance_t}});
  json["polynomial_clearance"] = {{"min", v.polynomial_clearance},
                                  {"x", v.polynomial_clearance_x}};
  json["bound_violation"] = replay_only({{"rope", v.rope_violation},
                                         {"sway", v.sway_violation},
                                         {"min_depth", v.min_depth_violation}});
  json["energy"] = {{"epigraph", v.epigraph_energy},
                    {"polynomial", ByDrive(v.polynomial_energy_by_drive)},
                    {"replay", replay_only(ByDrive(v.replay_energy_by_drive))}};
  json["collocation_defect"] = {{"max", v.max_collocation_defect},
                                {"by_state", std::move(defects)}};
  return json;
}

}  // namespace stsopt::io
