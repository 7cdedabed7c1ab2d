#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "bindings.h"
#include "io/solution_json.h"
#include "io/verification_json.h"
#include "solve_arguments.h"
#include "stsopt/io.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt::python {
namespace {

// A solve that ran but did not converge: not a solution (README, exit code 3).
class SolveFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What stsopt.solve returns: the solution and, unless verify=False, its verification.
struct SolvedMove {
  Solution solution;
  std::optional<Verification> verification;
};

// The trajectory as trajectory.csv's columns, one NumPy array each (SI).
py::dict TrajectoryArrays(const Solution& solution) {
  int count = 0;
  const char* const* names = TrajectoryColumns(&count);
  const py::ssize_t points = static_cast<py::ssize_t>(solution.trajectory.size());
  std::vector<py::array_t<double>> columns;
  for (int c = 0; c < count; ++c) columns.emplace_back(points);
  for (py::ssize_t i = 0; i < points; ++i) {
    const std::vector<double> row = io::TrajectoryRow(solution.trajectory[i]);
    for (int c = 0; c < count; ++c) columns[c].mutable_at(i) = row[c];
  }
  py::dict arrays;
  for (int c = 0; c < count; ++c) arrays[names[c]] = columns[c];
  return arrays;
}

SolvedMove SolveMove(const Scenario& scenario, std::optional<double> alpha, bool verify,
                     const std::string& backend, double time_limit,
                     const std::map<std::string, py::object>& ipopt_options, py::kwargs overrides) {
  if (alpha) overrides["alpha"] = *alpha;
  const Scenario solved = WithOverrides(scenario, overrides);
  const SolveOptions options = SolveOptionsFrom(backend, time_limit, ipopt_options);
  SolvedMove move;
  {
    py::gil_scoped_release unlocked;
    move.solution = Solve(solved, options);
  }
  const SolveSummary& summary = move.solution.summary;
  if (summary.status == SolveStatus::kInvalidInput) throw py::value_error(summary.message);
  if (!summary.converged()) {
    throw SolveFailure(std::string("the solve did not converge: ") + ToString(summary.status) +
                       " (IPOPT status " + summary.solver_status + ") after " +
                       std::to_string(summary.iterations) + " iterations; diagnosis: " +
                       summary.message);
  }
  if (verify) {
    py::gil_scoped_release unlocked;
    move.verification = Verify(move.solution);
  }
  return move;
}

}  // namespace

SolveOptions SolveOptionsFrom(const std::string& backend, double time_limit,
                              const std::map<std::string, py::object>& ipopt_options) {
  SolveOptions options;
  std::string error;
  if (!BackendFromString(backend, &options.backend))
    throw py::value_error("backend: unknown backend \"" + backend +
                          "\" (expected \"ipopt-mumps\", \"ipopt-ldl\" or \"ipopt-stage\")");
  options.time_limit = time_limit;
  for (const auto& [name, value] : ipopt_options)
    options.ipopt_options[name] = py::str(value).cast<std::string>();
  if (!options.IsValid(&error)) throw py::value_error(error);
  return options;
}

void BindSolve(py::module_& module) {
  py::register_exception<SolveFailure>(module, "SolveError", PyExc_RuntimeError);
  py::class_<SolvedMove>(module, "Solution",
                         "A converged move (SI): its numbers, the trajectory as NumPy arrays "
                         "and, unless verify=False, the drive replay's verdict.")
      .def_property_readonly("objective",
                             [](const SolvedMove& m) { return m.solution.summary.objective; })
      .def_property_readonly("final_time", [](const SolvedMove& m) { return m.solution.final_time; })
      .def_property_readonly("energy", [](const SolvedMove& m) { return m.solution.energy_total(); },
                             "What the grid delivers over the move [J].")
      .def_property_readonly("energy_trolley",
                             [](const SolvedMove& m) { return m.solution.energy_trolley; })
      .def_property_readonly("energy_hoist",
                             [](const SolvedMove& m) { return m.solution.energy_hoist; })
      .def_property_readonly("iterations",
                             [](const SolvedMove& m) { return m.solution.summary.iterations; })
      .def_property_readonly("alpha", [](const SolvedMove& m) { return m.solution.scenario.alpha; })
      .def_property_readonly("scenario", [](const SolvedMove& m) { return m.solution.scenario; })
      .def_property_readonly(
          "verified",
          [](const SolvedMove& m) -> std::optional<bool> {
            if (!m.verification) return std::nullopt;
            return m.verification->verified();
          },
          "True or False from the drive replay; None when not verified (verify=False).")
      .def_property_readonly(
          "verification",
          [](const SolvedMove& m) -> py::object {
            if (!m.verification) return py::none();
            return JsonToPython(io::VerificationJson(*m.verification).dump());
          },
          "solution.json's \"verification\" object as a dict; None with verify=False.")
      .def_property_readonly(
          "trajectory", [](const SolvedMove& m) { return TrajectoryArrays(m.solution); },
          "trajectory.csv's columns (x_p, t, ..., in SI) as NumPy arrays of one length.")
      .def("to_dict",
           [](const SolvedMove& m) {
             return JsonToPython(SolutionToJson(
                 m.solution, m.verification ? &*m.verification : nullptr));
           },
           "solution.json as a dict: every summary number, the trajectory and the NLP point.")
      .def("report", [](const SolvedMove& m) { return ResultReport(m.solution); },
           "The lines `stsopt solve` prints for the result (s, kWh, kW).")
      .def("__repr__", [](const SolvedMove& m) {
        return "<stsopt.Solution alpha " + std::to_string(m.solution.scenario.alpha) +
               ", objective " + std::to_string(m.solution.summary.objective) + ", t_f " +
               std::to_string(m.solution.final_time) + " s>";
      });

  module.def("solve", &SolveMove, py::arg("scenario"), py::arg("alpha") = py::none(),
             py::kw_only(), py::arg("verify") = true,
             py::arg("backend") = std::string(ToString(SolveOptions().backend)),
             py::arg("time_limit") = 0.0,
             py::arg("ipopt_options") = std::map<std::string, py::object>{},
             "Solves one move, as `stsopt solve`, and returns a Solution. Keywords override "
             "the scenario's: phases, intervals, degree, time_intervals, aux_degree, grid, "
             "grading, max_interval_periods, clearance. Raises ValueError for bad input and "
             "stsopt.SolveError when the solve does not converge. Releases the GIL while "
             "solving.");
  module.def(
      "verify",
      [](const SolvedMove& move) {
        Verification verification;
        {
          py::gil_scoped_release unlocked;
          verification = Verify(move.solution);
        }
        return JsonToPython(io::VerificationJson(verification).dump());
      },
      py::arg("solution"),
      "Replays the solution again (drive replay and open loop) and returns the verification "
      "as a dict, as `stsopt verify` does.");
}

}  // namespace stsopt::python
