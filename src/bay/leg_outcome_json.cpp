// A leg's solve outcome as JSON (src/bay/leg_outcome_json.h).
#include "bay/leg_outcome_json.h"

#include <array>
#include <string>
#include <vector>

#include "pareto/point_json.h"

namespace stsopt::bay {

LegResult UnsolvedLeg(const BayLeg& leg, double alpha) {
  LegResult result;
  result.move = leg.move;
  result.kind = leg.kind;
  result.box = leg.box;
  result.payload_mass = leg.payload_mass;
  result.from = PlaceName(leg.from);
  result.to = PlaceName(leg.to);
  result.alpha = alpha;
  return result;
}

util::Json LegOutcomeToJson(const LegResult& r) {
  return util::Json{{"status", ToString(r.status)}, {"solver_status", r.solver_status},
                    {"message", r.message},         {"verified", r.verified},
                    {"not_verified", r.not_verified}, {"time", r.time},
                    {"energy", r.energy},           {"peak_power", r.peak_power},
                    {"iterations", r.iterations},   {"wall_time", r.wall_time},
                    {"path", r.path}};
}

LegResult LegOutcomeFromJson(LegResult result, const util::Json& json) {
  result.status = pareto::StatusFromJson(json.at("status"));
  result.solver_status = json.at("solver_status").get<std::string>();
  result.message = json.at("message").get<std::string>();
  result.verified = json.at("verified").get<bool>();
  result.not_verified = json.at("not_verified").get<std::string>();
  result.time = json.at("time").get<double>();
  result.energy = json.at("energy").get<double>();
  result.peak_power = json.at("peak_power").get<double>();
  result.iterations = json.at("iterations").get<int>();
  result.wall_time = json.at("wall_time").get<double>();
  result.path = json.at("path").get<std::vector<std::array<double, 2>>>();
  return result;
}

}  // namespace stsopt::bay
