// Scenario files: the schema of issue 2, read strictly so that a typo is an error, not a default.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/builtin_scenarios.h"
#include "io/drives_json.h"
#include "io/json_fields.h"
#include "stsopt/io.h"

namespace stsopt {

namespace {

using namespace io;  // the strict field readers

bool ToRange(const Json& value, const std::string& path, Range* range, std::string* error) {
  if (!value.is_array() || value.size() != 2) {
    const std::string got = value.is_array()
                                ? "an array of " + std::to_string(value.size()) + " elements"
                                : std::string(value.type_name());
    return Fail(error, path + ": expected an array of two numbers [min, max], got " + got);
  }
  return ToNumber(value[0], Index(path, 0), &range->min, error) &&
         ToNumber(value[1], Index(path, 1), &range->max, error);
}

bool ReadRange(const Json& object, const std::string& path, const char* key, Range* range,
               std::string* error) {
  const Json* field = nullptr;
  if (!FindField(object, path, key, true, &field, error)) return false;
  return ToRange(*field, Join(path, key), range, error);
}

// An optional number that stays absent (std::nullopt) when the file does not give it.
bool ReadOptionalNumber(const Json& object, const std::string& path, const char* key,
                        std::optional<double>* number, std::string* error) {
  const Json* field = nullptr;
  if (!FindField(object, path, key, false, &field, error)) return false;
  if (field == nullptr) return true;
  double value = 0.0;
  if (!ToNumber(*field, Join(path, key), &value, error)) return false;
  *number = value;
  return true;
}

// `vertical`: the optional straight lift ("lift" at the start, "lower" at the end).
bool ReadRestPoint(const Json& root, const char* key, const char* vertical, RestPoint* point,
                   std::string* error) {
  const Json* object = nullptr;
  return ReadObject(root, key, {"x", "depth", vertical}, true, &object, error) &&
         ReadNumber(*object, key, "x", &point->x, error) &&
         ReadNumber(*object, key, "depth", &point->depth, error) &&
         ReadNumber(*object, key, vertical, &point->vertical_travel, error, /*required=*/false);
}

bool ReadStacks(const Json& root, std::vector<Stack>* stacks, std::string* error) {
  const Json* array = nullptr;
  if (!FindField(root, "", "stacks", true, &array, error)) return false;
  if (!array->is_array()) {
    return Fail(error, std::string("stacks: expected an array, got ") + array->type_name());
  }
  stacks->clear();
  for (size_t i = 0; i < array->size(); ++i) {
    const std::string path = Index("stacks", i);
    const Json& object = (*array)[i];
    Stack stack;
    if (!CheckObject(object, path, {"from", "to", "height"}, error) ||
        !ReadNumber(object, path, "from", &stack.from, error) ||
        !ReadNumber(object, path, "to", &stack.to, error) ||
        !ReadNumber(object, path, "height", &stack.height, error)) {
      return false;
    }
    stacks->push_back(stack);
  }
  return true;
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
      !ReadStacks(root, &scenario->stacks, error)) {
    return false;
  }

  const Json* limits = nullptr;
  Limits& bounds = scenario->limits;
  if (!ReadObject(root, "limits",
                  {"min_depth", "rope_length", "sway_angle", "trolley_force", "hoist_force",
                   "clearance", "trolley_speed", "hoist_speed", "trolley_power", "hoist_power",
                   "grid_power"},
                  true, &limits, error) ||
      !ReadNumber(*limits, "limits", "min_depth", &bounds.min_depth, error) ||
      !ReadRange(*limits, "limits", "rope_length", &bounds.rope_length, error) ||
      !ReadNumber(*limits, "limits", "sway_angle", &bounds.sway_angle, error) ||
      !ReadRange(*limits, "limits", "trolley_force", &bounds.trolley_force, error) ||
      !ReadRange(*limits, "limits", "hoist_force", &bounds.hoist_force, error) ||
      // Optional: files from before it existed keep working, with no margin.
      !ReadNumber(*limits, "limits", "clearance", &bounds.clearance, error, /*required=*/false) ||
      // The drive limits: absent means the drive has none.
      !ReadOptionalNumber(*limits, "limits", "trolley_speed", &bounds.trolley_speed, error) ||
      !ReadOptionalNumber(*limits, "limits", "hoist_speed", &bounds.hoist_speed, error) ||
      !ReadOptionalNumber(*limits, "limits", "trolley_power", &bounds.trolley_power, error) ||
      !ReadOptionalNumber(*limits, "limits", "hoist_power", &bounds.hoist_power, error) ||
      !ReadOptionalNumber(*limits, "limits", "grid_power", &bounds.grid_power, error)) {
    return false;
  }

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
  const Json* discretization = nullptr;
  Discretization& settings = scenario->discretization;
  if (!ReadObject(root, "discretization",
                  {"intervals", "degree", "aux_degree", "grid", "grading", "phases",
                   "time_intervals", "max_interval_periods"},
                  false,
                  &discretization, error)) {
    return false;
  }
  // The phase kind first: the fields left out take its defaults.
  if (discretization != nullptr) {
    std::string phases = settings.phases;
    if (!ReadString(*discretization, "discretization", "phases", &phases, error,
                    /*required=*/false)) {
      return false;
    }
    settings = DefaultDiscretization(phases);
    const char* const key = "discretization";
    if (!ReadInteger(*discretization, key, "intervals", &settings.intervals, error) ||
        !ReadInteger(*discretization, key, "degree", &settings.degree, error) ||
        !ReadInteger(*discretization, key, "aux_degree", &settings.aux_degree, error) ||
        !ReadString(*discretization, key, "grid", &settings.grid, error, /*required=*/false) ||
        !ReadNumber(*discretization, key, "grading", &settings.grading, error,
                    /*required=*/false) ||
        !ReadInteger(*discretization, key, "time_intervals", &settings.time_intervals, error) ||
        !ReadOptionalNumber(*discretization, key, "max_interval_periods",
                            &settings.max_interval_periods, error)) {
      return false;
    }
  }

  // Optional, and so is each of its keys (the paper's 1 s and 1 J).
  const Json* objective = nullptr;
  ObjectiveScales& scales = scenario->objective;
  if (!ReadObject(root, "objective", {"time_scale", "energy_scale", "peak_weight"}, false,
                  &objective, error)) {
    return false;
  }
  if (objective != nullptr &&
      (!ReadNumber(*objective, "objective", "time_scale", &scales.time_scale, error,
                   /*required=*/false) ||
       !ReadNumber(*objective, "objective", "energy_scale", &scales.energy_scale, error,
                   /*required=*/false) ||
       !ReadNumber(*objective, "objective", "peak_weight", &scales.peak_weight, error,
                   /*required=*/false))) {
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
