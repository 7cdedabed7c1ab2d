# The Python module `stsopt` (pybind11 from Debian): build/python/stsopt*.so, so that
# `PYTHONPATH=build/python python3 -c "import stsopt"` works from the build tree (README,
# "Python").
pybind11_add_module(stsopt_python MODULE
  module.cpp
  scenario_binding.cpp
  solve_binding.cpp
  pareto_binding.cpp
)
set_target_properties(stsopt_python PROPERTIES OUTPUT_NAME stsopt
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(stsopt_python PRIVATE stsopt nlohmann_json::nlohmann_json)
# The bindings read the library's JSON writers (io/solution_json.h), as the tests do.
target_include_directories(stsopt_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(stsopt_python PRIVATE -Wall -Wextra)

if(STSOPT_BUILD_TESTS)
  add_test(NAME python_bindings
           COMMAND ${PYTHON_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/tests
                   -p "test_*.py" -v)
  set_tests_properties(python_bindings PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;STSOPT_CLI=$<TARGET_FILE:stsopt_cli>;STSOPT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    LABELS unit TIMEOUT 600)
endif()
