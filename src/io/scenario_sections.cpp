#include "io/scenario_sections.h"

namespace stsopt::io {
namespace {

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

}  // namespace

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

bool ReadLimits(const Json& root, Limits* bounds, std::string* error) {
  const Json* limits = nullptr;
  return ReadObject(root, "limits",
                    {"min_depth", "rope_length", "sway_angle", "trolley_force", "hoist_force",
                     "clearance", "trolley_speed", "hoist_speed", "trolley_power", "hoist_power",
                     "grid_power"},
                    true, &limits, error) &&
         ReadNumber(*limits, "limits", "min_depth", &bounds->min_depth, error) &&
         ReadRange(*limits, "limits", "rope_length", &bounds->rope_length, error) &&
         ReadNumber(*limits, "limits", "sway_angle", &bounds->sway_angle, error) &&
         ReadRange(*limits, "limits", "trolley_force", &bounds->trolley_force, error) &&
         ReadRange(*limits, "limits", "hoist_force", &bounds->hoist_force, error) &&
         // Optional: files from before it existed keep working, with no margin.
         ReadNumber(*limits, "limits", "clearance", &bounds->clearance, error,
                    /*required=*/false) &&
         // The drive limits: absent means the drive has none.
         ReadOptionalNumber(*limits, "limits", "trolley_speed", &bounds->trolley_speed, error) &&
         ReadOptionalNumber(*limits, "limits", "hoist_speed", &bounds->hoist_speed, error) &&
         ReadOptionalNumber(*limits, "limits", "trolley_power", &bounds->trolley_power, error) &&
         ReadOptionalNumber(*limits, "limits", "hoist_power", &bounds->hoist_power, error) &&
         ReadOptionalNumber(*limits, "limits", "grid_power", &bounds->grid_power, error);
}

bool ReadDiscretization(const Json& root, Discretization* settings, std::string* error) {
  const Json* discretization = nullptr;
  if (!ReadObject(root, "discretization",
                  {"intervals", "degree", "aux_degree", "grid", "grading", "phases",
                   "time_intervals", "max_interval_periods"},
                  false, &discretization, error)) {
    return false;
  }
  if (discretization == nullptr) return true;
  // The phase kind first: the fields left out take its defaults.
  std::string phases = settings->phases;
  if (!ReadString(*discretization, "discretization", "phases", &phases, error,
                  /*required=*/false)) {
    return false;
  }
  *settings = DefaultDiscretization(phases);
  const char* const key = "discretization";
  return ReadInteger(*discretization, key, "intervals", &settings->intervals, error) &&
         ReadInteger(*discretization, key, "degree", &settings->degree, error) &&
         ReadInteger(*discretization, key, "aux_degree", &settings->aux_degree, error) &&
         ReadString(*discretization, key, "grid", &settings->grid, error, /*required=*/false) &&
         ReadNumber(*discretization, key, "grading", &settings->grading, error,
                    /*required=*/false) &&
         ReadInteger(*discretization, key, "time_intervals", &settings->time_intervals, error) &&
         ReadOptionalNumber(*discretization, key, "max_interval_periods",
                            &settings->max_interval_periods, error);
}

bool ReadObjective(const Json& root, ObjectiveScales* scales, std::string* error) {
  const Json* objective = nullptr;
  if (!ReadObject(root, "objective", {"time_scale", "energy_scale", "peak_weight"}, false,
                  &objective, error)) {
    return false;
  }
  // Each optional (the paper's 1 s and 1 J).
  return objective == nullptr ||
         (ReadNumber(*objective, "objective", "time_scale", &scales->time_scale, error,
                     /*required=*/false) &&
          ReadNumber(*objective, "objective", "energy_scale", &scales->energy_scale, error,
                     /*required=*/false) &&
          ReadNumber(*objective, "objective", "peak_weight", &scales->peak_weight, error,
                     /*required=*/false));
}

bool ReadStacks(const Json& root, const char* key, std::vector<Stack>* stacks,
                std::string* error) {
  const Json* array = nullptr;
  if (!FindField(root, "", key, true, &array, error)) return false;
  if (!array->is_array()) {
    return Fail(error, std::string(key) + ": expected an array, got " + array->type_name());
  }
  stacks->clear();
  for (size_t i = 0; i < array->size(); ++i) {
    const std::string path = Index(key, i);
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

}  // namespace stsopt::io
