#include "pareto/point_json.h"

#include <stdexcept>

#include "util/enum_names.h"

namespace stsopt::pareto {

SolveStatus StatusFromJson(const Json& json) {
  const std::string name = json.get<std::string>();
  SolveStatus status;
  if (!SolveStatusFromString(name, &status))
    throw std::invalid_argument("unknown solve status '" + name + "'");
  return status;
}

StartKind StartKindFromString(const std::string& name) {
  static const StartKind kStarts[] = {StartKind::kCold, StartKind::kWarm,
                                      StartKind::kColdAfterWarm};
  StartKind start;
  if (util::EnumFromName(kStarts, name, &start)) return start;
  throw std::invalid_argument("unknown start kind '" + name + "'");
}

Json PointToJson(const ParetoPoint& p) {
  Json json;
  json["alpha"] = p.alpha;
  json["status"] = ToString(p.status);
  json["solver_status"] = p.solver_status;
  json["final_time"] = p.final_time;
  json["energy_trolley"] = p.energy_trolley;
  json["energy_hoist"] = p.energy_hoist;
  json["energy_auxiliary"] = p.energy_auxiliary;
  json["energy_storage"] = p.energy_storage;
  json["energy_total"] = p.energy_total();
  json["objective"] = p.objective;
  json["iterations"] = p.iterations;
  json["wall_s"] = p.wall_time;
  json["dominated"] = p.dominated;
  json["start"] = ToString(p.start);
  if (p.start != StartKind::kCold) json["warm_start_alpha"] = p.warm_start_alpha;
  if (p.start == StartKind::kColdAfterWarm) json["warm_iterations"] = p.warm_iterations;
  if (!p.message.empty()) json["message"] = p.message;
  return json;
}

ParetoPoint PointFromJson(const Json& json) {
  ParetoPoint p;
  p.alpha = json.at("alpha").get<double>();
  p.status = StatusFromJson(json.at("status"));
  p.solver_status = json.at("solver_status").get<std::string>();
  p.final_time = json.at("final_time").get<double>();
  p.energy_trolley = json.at("energy_trolley").get<double>();
  p.energy_hoist = json.at("energy_hoist").get<double>();
  p.energy_auxiliary = json.value("energy_auxiliary", 0.0);
  p.energy_storage = json.value("energy_storage", 0.0);
  p.objective = json.at("objective").get<double>();
  p.iterations = json.at("iterations").get<int>();
  p.wall_time = json.at("wall_s").get<double>();
  p.dominated = json.at("dominated").get<bool>();
  p.start = StartKindFromString(json.at("start").get<std::string>());
  if (p.start != StartKind::kCold) p.warm_start_alpha = json.at("warm_start_alpha").get<double>();
  if (p.start == StartKind::kColdAfterWarm)
    p.warm_iterations = json.at("warm_iterations").get<int>();
  p.message = json.value("message", std::string());
  return p;
}

Json SummaryToJson(const SolveSummary& s) {
  return Json{{"status", ToString(s.status)},
              {"solver_status", s.solver_status},
              {"message", s.message},
              {"iterations", s.iterations},
              {"objective", s.objective},
              {"wall_time", s.wall_time},
              {"evaluation_time", s.evaluation_time},
              {"solver_time", s.solver_time},
              {"num_variables", s.num_variables},
              {"num_constraints", s.num_constraints},
              {"jacobian_nonzeros", s.jacobian_nonzeros},
              {"hessian_nonzeros", s.hessian_nonzeros}};
}

SolveSummary SummaryFromJson(const Json& json) {
  SolveSummary s;
  s.status = StatusFromJson(json.at("status"));
  s.solver_status = json.at("solver_status").get<std::string>();
  s.message = json.at("message").get<std::string>();
  s.iterations = json.at("iterations").get<int>();
  s.objective = json.at("objective").get<double>();
  s.wall_time = json.at("wall_time").get<double>();
  s.evaluation_time = json.at("evaluation_time").get<double>();
  s.solver_time = json.at("solver_time").get<double>();
  s.num_variables = json.at("num_variables").get<int>();
  s.num_constraints = json.at("num_constraints").get<int>();
  s.jacobian_nonzeros = json.at("jacobian_nonzeros").get<int>();
  s.hessian_nonzeros = json.at("hessian_nonzeros").get<int>();
  return s;
}

Json IterateToJson(const NlpIterate& it) {
  return Json{{"x", it.x},
              {"bound_multipliers_lower", it.bound_multipliers_lower},
              {"bound_multipliers_upper", it.bound_multipliers_upper},
              {"constraint_multipliers", it.constraint_multipliers}};
}

NlpIterate IterateFromJson(const Json& json) {
  NlpIterate it;
  it.x = json.at("x").get<std::vector<double>>();
  it.bound_multipliers_lower = json.at("bound_multipliers_lower").get<std::vector<double>>();
  it.bound_multipliers_upper = json.at("bound_multipliers_upper").get<std::vector<double>>();
  it.constraint_multipliers = json.at("constraint_multipliers").get<std::vector<double>>();
  return it;
}

}  // namespace stsopt::pareto
