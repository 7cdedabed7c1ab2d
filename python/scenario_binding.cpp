#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "bindings.h"
#include "stsopt/io.h"

namespace stsopt::python {
namespace {

// A dict is read as a scenario file's JSON; a str or path as LoadScenario takes it (a file, or
// a built-in name such as "paper").
Scenario ScenarioFrom(const py::object& source) {
  Scenario scenario;
  std::string error;
  if (py::isinstance<py::dict>(source)) {
    const std::string text = py::str(py::module_::import("json").attr("dumps")(source));
    if (!ParseScenario(text, &scenario, &error)) throw py::value_error(error);
    return scenario;
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
  if (!LoadScenario(path, &scenario, &error)) throw py::value_error(error);
  return scenario;
}

}  // namespace

py::object JsonToPython(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

Scenario WithOverrides(const Scenario& scenario, const py::kwargs& overrides) {
  Scenario changed = scenario;
  Discretization& d = changed.discretization;
  // The phase kind first: switching it starts from that kind's defaults, as on the CLI.
  if (overrides.contains("phases")) SwitchPhases(&d, overrides["phases"].cast<std::string>());
  for (const auto& [key, value] : overrides) {
    const std::string name = py::str(key);
    if (name == "phases") continue;
    if (name == "alpha") changed.alpha = value.cast<double>();
    else if (name == "intervals") d.intervals = value.cast<int>();
    else if (name == "degree") d.degree = value.cast<int>();
    else if (name == "time_intervals") d.time_intervals = value.cast<int>();
    else if (name == "aux_degree") d.aux_degree = value.cast<int>();
    else if (name == "grid") d.grid = value.cast<std::string>();
    else if (name == "grading") d.grading = value.cast<double>();
    else if (name == "max_interval_periods") d.max_interval_periods = value.cast<double>();
    else if (name == "clearance") changed.limits.clearance = value.cast<double>();
    else throw py::type_error("unexpected keyword argument '" + name + "'");
  }
  std::string error;
  if (!changed.IsValid(&error)) throw py::value_error(error);
  return changed;
}

void BindScenario(py::module_& module) {
  py::class_<Scenario>(module, "Scenario",
                       "A crane move: the crane, the stacks, the limits, the discretization and "
                       "alpha, validated as the command line validates a scenario file.")
      .def(py::init(&ScenarioFrom), py::arg("source"),
           "From a dict (a scenario file's JSON), a file path, or a built-in name "
           "(stsopt.builtin_scenarios()); raises ValueError naming the field that is wrong.")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("alpha", [](const Scenario& s) { return s.alpha; })
      .def("to_dict", [](const Scenario& s) { return JsonToPython(ScenarioToJson(s)); },
           "The scenario as a scenario file's JSON (SI), every default written out.")
      .def("__repr__", [](const Scenario& s) {
        return "<stsopt.Scenario '" + s.name + "', alpha " + std::to_string(s.alpha) + ", " +
               DiscretizationLabel(s.discretization) + ">";
      });
  module.def("builtin_scenarios", &BuiltInScenarioNames,
             "The names Scenario() knows without a file: the paper and the real presets.");
}

}  // namespace stsopt::python
