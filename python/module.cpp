#include "bindings.h"

PYBIND11_MODULE(stsopt, module) {
  module.doc() =
      "Time- and energy-optimal trajectories for ship-to-shore container cranes: the C++ "
      "library stsopt from Python (SI units throughout).";
  stsopt::python::BindScenario(module);
  stsopt::python::BindSolve(module);
  stsopt::python::BindPareto(module);
}
