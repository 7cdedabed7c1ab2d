// Scenario files: the schema of issue 2, read strictly so that a typo is an error, not a default.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/builtin_scenarios.h"
#include "io/drives_json.h"
#include "io/json_fields.h"
#include "io/scenario_sections.h"
#include "stsopt/io.h"

namespace stsopt {

namespace {

using namespace io;  // the strict field readers

// `vertical`: the optional straight lift ("lift" at the start, "lower" at the end).
bool ReadRestPoint(const Json& root, const char* key, const char* vertical, RestPoint* point,
                   std::string* error) {
  const Json* object = nullptr;
  return ReadObject(root, key, {"x", "depth", vertical}, true, &object, error) &&
         ReadNumber(*object, key, "x", &point->x, error) &&
         ReadNumber(*object, key, "depth", &point->depth, error) &&
         ReadNumber(*object, key, vertical, &point->vertical_travel, error, /*required=*/false);
}

bool ReadScenario(const Json& root, Scenario* scenario, std::string* error) {
  if (!CheckObject(root, "",
                   {"name", "crane", "regeneration", "rail_height", "start", "end", "stacks",
                     "limits", "container", "discretization", "objective", "drives", "alpha"},
                   error)) {
    return false;
  }
  if (!ReadString(root, "", "name", &scenario->name, error)) return false;

  const Json* crane = nullptr;
  CraneParameters& parameters = scenario->crane;
  if (!ReadObject(root, "crane", {"trolley_mass", "payload_mass", "gravity"}, true, &crane,
                  error) ||
      !ReadNumber(*crane, "crane", "trolley_mass", &parameters.trolley_mass, error) ||
      !ReadNumber(*crane, "crane", "payload_mass", &parameters.payload_mass, error) ||
      !ReadNumber(*crane, "crane", "gravity", &parameters.gravity, error)) {
    return false;
  }

  if (!ReadRegenerationAndDrives(root, scenario, error)) return false;

  if (!ReadNumber(root, "", "rail_height", &scenario->rail_height, error) ||
      !ReadRestPoint(root, "start", "lift", &scenario->start, error) ||
      !ReadRestPoint(root, "end", "lower", &scenario->end, error) ||
      !ReadStacks(root, "stacks", &scenario->stacks, error)) {
    return false;
  }

  if (!ReadLimits(root, &scenario->limits, error)) return false;

  // Optional (a point payload without it); when given, both keys are required.
  const Json* container = nullptr;
  if (!ReadObject(root, "container", {"width", "height"}, false, &container, error)) return false;
  if (container != nullptr) {
    Container box;
    if (!ReadNumber(*container, "container", "width", &box.width, error) ||
        !ReadNumber(*container, "container", "height", &box.height, error)) {
      return false;
    }
    scenario->container = box;
  }

  // Optional; each of its keys is optional too and keeps the default of its phase kind.
  if (!ReadDiscretization(root, &scenario->discretization, error) ||
      !ReadObjective(root, &scenario->objective, error)) {
    return false;
  }

  return ReadNumber(root, "", "alpha", &scenario->alpha, error, /*required=*/false);
}

}  // namespace

bool ParseScenario(const std::string& json_text, Scenario* scenario, std::string* error) {
  Json document;
  if (!ParseDocument(json_text, &document, error)) return false;
  // Start from the defaults, which the optional fields keep.
  Scenario parsed;
  if (!ReadScenario(document, &parsed, error) || !parsed.IsValid(error)) return false;
  *scenario = std::move(parsed);
  return true;
}

bool LoadScenario(const std::string& name_or_path, Scenario* scenario, std::string* error) {
  if (name_or_path == "paper") {
    *scenario = PaperScenario();
    return true;
  }
  for (const io::BuiltInScenario& builtin : io::BuiltInScenarios()) {
    if (name_or_path != builtin.name) continue;
    std::string parse_error;
    if (!ParseScenario(builtin.json, scenario, &parse_error))
      return Fail(error, std::string("built-in scenario ") + builtin.name + ": " + parse_error);
    return true;
  }
  std::string text;
  if (!ReadTextFile(name_or_path, "scenario file", &text, error)) return false;
  std::string parse_error;
  if (!ParseScenario(text, scenario, &parse_error)) {
    return Fail(error, name_or_path + ": " + parse_error);
  }
  return true;
}

std::vector<std::string> BuiltInScenarioNames() {
  std::vector<std::string> names{"paper"};
  for (const io::BuiltInScenario& builtin : io::BuiltInScenarios()) names.push_back(builtin.name);
  return names;
}

std::string ScenarioToJson(const Scenario& scenario, int indent) {
  using Ordered = nlohmann::ordered_json;  // keeps the schema's field order
  const auto range = [](const Range& r) { return Ordered::array({r.min, r.max}); };
  Ordered stacks = Ordered::array();
  for (const Stack& stack : scenario.stacks) {
    stacks.push_back({{"from", stack.from}, {"to", stack.to}, {"height", stack.height}});
  }
  const Limits& limits = scenario.limits;
  Ordered json;
  json["name"] = scenario.name;
  json["crane"] = {{"trolley_mass", scenario.crane.trolley_mass},
                   {"payload_mass", scenario.crane.payload_mass},
                   {"gravity", scenario.crane.gravity}};
  json["regeneration"] = {{"trolley", scenario.regeneration.trolley},
                          {"hoist", scenario.regeneration.hoist}};
  json["rail_height"] = scenario.rail_height;
  json["start"] = {{"x", scenario.start.x}, {"depth", scenario.start.depth}};
  json["end"] = {{"x", scenario.end.x}, {"depth", scenario.end.depth}};
  // Only when given, so that files of moves without them read as before.
  if (scenario.start.vertical_travel != 0.0) json["start"]["lift"] = scenario.start.vertical_travel;
  if (scenario.end.vertical_travel != 0.0) json["end"]["lower"] = scenario.end.vertical_travel;
  json["stacks"] = std::move(stacks);
  json["limits"] = {{"min_depth", limits.min_depth},
                    {"rope_length", range(limits.rope_length)},
                    {"sway_angle", limits.sway_angle},
                    {"trolley_force", range(limits.trolley_force)},
                    {"hoist_force", range(limits.hoist_force)},
                    {"clearance", limits.clearance}};
  const std::pair<const char*, const std::optional<double>&> drive_limits[] = {
      {"trolley_speed", limits.trolley_speed}, {"hoist_speed", limits.hoist_speed},
      {"trolley_power", limits.trolley_power}, {"hoist_power", limits.hoist_power},
      {"grid_power", limits.grid_power}};
  for (const auto& [key, limit] : drive_limits) {
    if (limit.has_value()) json["limits"][key] = *limit;  // absent: no limit
  }
  if (scenario.container.has_value()) {
    json["container"] = {{"width", scenario.container->width},
                         {"height", scenario.container->height}};
  }
  json["discretization"] = {{"intervals", scenario.discretization.intervals},
                            {"degree", scenario.discretization.degree},
                            {"aux_degree", scenario.discretization.aux_degree},
                            {"grid", scenario.discretization.grid},
                            {"grading", scenario.discretization.grading},
                            {"phases", scenario.discretization.phases},
                            {"time_intervals", scenario.discretization.time_intervals}};
  if (scenario.discretization.max_interval_periods)  // absent: no bound
    json["discretization"]["max_interval_periods"] =
        *scenario.discretization.max_interval_periods;
  json["objective"] = {{"time_scale", scenario.objective.time_scale},
                       {"energy_scale", scenario.objective.energy_scale}};
  // Only when given, so that files without a peak penalty read as before.
  if (scenario.objective.peak_weight != 0.0)
    json["objective"]["peak_weight"] = scenario.objective.peak_weight;
  json["drives"] = io::DrivesToJson(scenario.drives);
  json["alpha"] = scenario.alpha;
  // A name from the command line need not be valid UTF-8; never throw over it.
  return json.dump(indent, ' ', false, Ordered::error_handler_t::replace);
}

}  // namespace stsopt
