find_package(GTest REQUIRED)
include(GoogleTest)

# The executables whose tests are mostly whole solves and sweeps, 83 % of the suite's time
# (2070 of 2490 s of CPU on a shared 2-core machine): `make test-sanitize` leaves this ctest
# label out (README, "Robustness checks"); the readers, the model, the transcription, the
# replay and the linear algebra still run under the sanitizers, and so do single solves.
set(STSOPT_SOLVE_HEAVY_TESTS test_paper_solve test_time_phases test_pareto test_pareto_cli
    test_replay test_ipopt_retry test_warm_start test_mirrored_move test_drive_limits
    test_cli_next_steps test_convergence test_figures_cli test_drive_solve
    test_random_scenario_solves test_storage_solve test_plan_run test_plan_journal
    test_slow_moves test_html_report_sweep)
# Off where they would not run (`make test-sanitize` without them): their compile is saved too.
option(STSOPT_BUILD_SOLVE_HEAVY_TESTS "Build the tests labelled solve-heavy" ON)

# One GoogleTest executable per component; each file below tests one thing.
function(stsopt_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE stsopt GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    STSOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STSOPT_CLI="$<TARGET_FILE:stsopt_cli>")
  add_dependencies(${name} stsopt_cli)
  set(labels unit)
  if(name IN_LIST STSOPT_SOLVE_HEAVY_TESTS)
    set(labels solve-heavy)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${labels})
endfunction()

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The command line's own pieces, tested without running the binary.
set(test_cli_units_sources ${PROJECT_SOURCE_DIR}/app/sweep_eta.cpp
    ${PROJECT_SOURCE_DIR}/app/option_suggestion.cpp
    ${PROJECT_SOURCE_DIR}/app/not_verified_advice.cpp ${PROJECT_SOURCE_DIR}/app/cli_common.cpp
    ${PROJECT_SOURCE_DIR}/app/solve_progress.cpp)
# The random-scenario generator (also built into bench/'s study).
set(test_random_scenarios_sources random_scenarios.cpp)
set(test_random_scenario_solves_sources random_scenarios.cpp)
# The fuzzers' entry points, run on the inputs they once crashed.
set(test_fuzz_regressions_sources ${PROJECT_SOURCE_DIR}/fuzz/reader_entry_points.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(NOT STSOPT_BUILD_SOLVE_HEAVY_TESTS AND name IN_LIST STSOPT_SOLVE_HEAVY_TESTS)
    continue()
  endif()
  stsopt_test(${name} ${${name}_sources})
endforeach()
target_include_directories(test_cli_units PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
# Records IPOPT's MA27 calls (HSLLoader.h's LSL_setMA27).
target_link_libraries(test_kkt_stage_order PRIVATE PkgConfig::IPOPT)

# make install, used by a project of its own (tests/consumer) and by the installed CLI. Not
# under the sanitizers: the consumer is built without them and could not link their library.
if(NOT STSOPT_SANITIZE)
  find_program(STSOPT_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME install_and_use
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${STSOPT_TEST_PYTHON})
  set_tests_properties(install_and_use PROPERTIES LABELS unit TIMEOUT 600)
endif()

# The HTML report in headless Chromium (README, "Report"): skipped (exit 77) only where chromium,
# chromedriver or python3-selenium is missing, and failed instead under CI. Not under the
# sanitizers (make test-sanitize): the page's script is the browser's, not ours to instrument.
if(NOT STSOPT_SANITIZE)
  find_program(STSOPT_BROWSER_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME report_in_browser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_in_browser.sh
                   $<TARGET_FILE:stsopt_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${STSOPT_BROWSER_PYTHON})
  set_tests_properties(report_in_browser PROPERTIES LABELS browser TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endif()
