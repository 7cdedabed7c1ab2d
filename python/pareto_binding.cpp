#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "pareto/point_json.h"
#include "solve_arguments.h"
#include "stsopt/pareto.h"

namespace stsopt::python {
namespace {

// pareto.json's point (its field names), with `converged` beside the status.
py::dict PointDict(const ParetoPoint& point) {
  py::dict d = JsonToPython(pareto::PointToJson(point).dump());
  d["converged"] = point.converged();
  return d;
}

py::list Pareto(const Scenario& scenario, std::optional<std::vector<double>> alphas, int jobs,
                bool continuation, bool verify, const std::string& backend, double time_limit,
                const std::map<std::string, py::object>& ipopt_options, py::kwargs overrides) {
  const Scenario swept = WithOverrides(scenario, overrides);
  ParetoOptions options;
  if (alphas) {
    options.alphas = *alphas;
    options.highlight = DefaultHighlights(options.alphas);
  }
  options.jobs = jobs;
  options.continuation = continuation;
  options.verify = verify;
  options.solve = SolveOptionsFrom(backend, time_limit, ipopt_options);
  std::string error;
  if (!options.IsValid(&error)) throw py::value_error(error);
  ParetoFront front;
  {
    py::gil_scoped_release unlocked;
    front = SweepParetoFront(swept, options, &error);
  }
  if (!error.empty()) throw py::value_error(error);
  py::list points;
  for (const ParetoPoint& point : front.points) points.append(PointDict(point));
  return points;
}

}  // namespace

void BindPareto(py::module_& module) {
  module.def("default_alphas", &DefaultParetoAlphas, "The sweep's default alphas (0.01..0.99).");
  module.def("pareto", &Pareto, py::arg("scenario"), py::arg("alphas") = py::none(),
             py::kw_only(), py::arg("jobs") = 1, py::arg("continuation") = true,
             py::arg("verify") = true,
             py::arg("backend") = std::string(ToString(SolveOptions().backend)),
             py::arg("time_limit") = 0.0,
             py::arg("ipopt_options") = std::map<std::string, py::object>{},
             "Sweeps alpha as `stsopt pareto` does and returns one dict per alpha (ascending), "
             "pareto.json's point with `converged` beside it: alpha, status, final_time [s], "
             "energy_trolley, energy_hoist, energy_total [J], objective, iterations, "
             "dominated, start, ... A point that did not "
             "converge is in the list with its status, never as a solution. The keywords of "
             "solve() override the scenario. Releases the GIL while sweeping.");
}

}  // namespace stsopt::python
