cmake_minimum_required(VERSION 3.18)
project(stsopt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STSOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STSOPT_BUILD_BENCHMARKS "Build the Google Benchmark timings" ON)
option(STSOPT_BUILD_PYTHON "Build the Python module stsopt (pybind11)" ON)
# `make test-sanitize` and `make fuzz` (README, "Robustness checks") build in their own folders
# with these; every target, the library included, is instrumented alike.
set(STSOPT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(STSOPT_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only)" OFF)
if(STSOPT_SANITIZE)
  # A UBSan report stops the test that made it, so it fails instead of scrolling past.
  add_compile_options(-fsanitize=${STSOPT_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${STSOPT_SANITIZE})
endif()
if(STSOPT_BUILD_FUZZERS)
  # Coverage for libFuzzer in the library too; the fuzzers link the fuzzer runtime itself.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.71 REQUIRED)  # header-only: Boost.Odeint for the time-domain replay
# SuiteSparse (Debian ships no CMake or pkg-config files for it): AMD orders our LDL^T.
find_path(SUITESPARSE_INCLUDE_DIR suitesparse/amd.h REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
# LAPACKE (Debian's liblapacke-dev, on the reference LAPACK and BLAS MUMPS already uses): the
# dense Bunch-Kaufman factorization (dsytrf / dsytrs) of the stage-ordered LDL^T.
find_path(LAPACKE_INCLUDE_DIR lapacke.h REQUIRED)
find_library(LAPACKE_LIBRARY lapacke REQUIRED)
find_package(OpenSSL REQUIRED)  # libcrypto: the SHA-256 tying trajectory.csv to solution.json

# The built-in real-scale scenarios: scenarios/<file>.json, compiled in as <file> with '-' for '_'.
set(STSOPT_PRESETS post_panamax_discharge megamax_load)
set(STSOPT_PRESET_TABLE "")
foreach(preset ${STSOPT_PRESETS})
  set(preset_file ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${preset}.json)
  file(READ ${preset_file} preset_text)
  string(REPLACE "_" "-" preset_name ${preset})
  string(APPEND STSOPT_PRESET_TABLE "      {\"${preset_name}\", R\"stsopt(${preset_text})stsopt\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${preset_file})
endforeach()
configure_file(src/io/builtin_scenarios.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp
               @ONLY)

# The HTML report's page (stsopt report), compiled in from its own source files: each one a raw
# string, so the delimiter must not occur in it.
foreach(part html css js)
  set(part_file ${CMAKE_CURRENT_SOURCE_DIR}/src/report/html/report.${part})
  file(READ ${part_file} part_text)
  string(FIND "${part_text}" ")stsopt_page\"" delimiter_at)
  if(NOT delimiter_at EQUAL -1)
    message(FATAL_ERROR "${part_file} holds the raw-string delimiter )stsopt_page\"")
  endif()
  string(TOUPPER ${part} part_upper)
  set(STSOPT_REPORT_${part_upper} "${part_text}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${part_file})
endforeach()
configure_file(src/report/html_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/html_page.cpp @ONLY)

add_library(stsopt
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/html_page.cpp
  src/scenario/scenario.cpp
  src/scenario/discretization_checks.cpp
  src/scenario/limit_checks.cpp
  src/scenario/model_checks.cpp
  src/scenario/number_checks.cpp
  src/scenario/rest_point_checks.cpp
  src/scenario/stack_checks.cpp
  src/scenario/drive_checks.cpp
  src/scenario/storage_checks.cpp
  src/validation_messages.cpp
  src/footprint.cpp
  src/solve.cpp
  src/failure_advice.cpp
  src/solve_summary.cpp
  src/solve_options.cpp
  src/problem_size_estimate.cpp
  src/power_peaks.cpp
  src/result_report.cpp
  src/objective_advice.cpp
  src/util/human_units.cpp
  src/model/crane_model.cpp
  src/model/drive_losses.cpp
  src/transcription/energy_breakdown.cpp
  src/transcription/gauss_legendre.cpp
  src/transcription/lagrange_basis.cpp
  src/transcription/grid.cpp
  src/transcription/grid_obstacles.cpp
  src/transcription/variable_layout.cpp
  src/transcription/spatial_stages.cpp
  src/transcription/time_stages.cpp
  src/transcription/time_phase_rows.cpp
  src/transcription/time_phase_guess.cpp
  src/transcription/spatial_phase_guess.cpp
  src/transcription/phase_scales.cpp
  src/transcription/vertical_phase_guess.cpp
  src/transcription/phase_plan.cpp
  src/transcription/term_assembly.cpp
  src/transcription/row_family.cpp
  src/transcription/collocation_defects.cpp
  src/transcription/epigraph_rows.cpp
  src/transcription/drive_limit_rows.cpp
  src/transcription/storage_rows.cpp
  src/transcription/storage_piece.cpp
  src/transcription/peak_power_piece.cpp
  src/transcription/storage_outcome.cpp
  src/transcription/state_bounds.cpp
  src/transcription/boundary_conditions.cpp
  src/transcription/collocation_problem.cpp
  src/transcription/interval_duration_rows.cpp
  src/transcription/move_scale.cpp
  src/transcription/resolution_bound.cpp
  src/transcription/trajectory_points.cpp
  src/transcription/initial_guess.cpp
  src/transcription/guess_stretch.cpp
  src/transcription/characteristic_scales.cpp
  src/transcription/solver_frame.cpp
  src/nlp/scaled_problem.cpp
  src/nlp/warm_start.cpp
  src/solver/ipopt_solver.cpp
  src/solver/ipopt_cold_retry.cpp
  src/solver/ipopt_nlp_solver.cpp
  src/solver/stage_ipm_nlp_solver.cpp
  src/solver/nlp_solver.cpp
  src/solver/kkt_backend.cpp
  src/solver/kkt_stage_order.cpp
  src/ip_algorithm/slack_form.cpp
  src/ip_algorithm/augmented_system.cpp
  src/ip_algorithm/inertia_correction.cpp
  src/ip_algorithm/ip_iterate.cpp
  src/ip_algorithm/barrier_update.cpp
  src/ip_algorithm/filter.cpp
  src/ip_algorithm/line_search.cpp
  src/ip_algorithm/optimality_error.cpp
  src/ip_algorithm/ip_solver.cpp
  src/backend.cpp
  src/linear_solver/symmetric_matrix.cpp
  src/linear_solver/amd_ordering.cpp
  src/linear_solver/sparse_ldlt.cpp
  src/linear_solver/block_ldlt.cpp
  src/linear_solver/pivoting_ldlt.cpp
  src/linear_solver/stage_interior.cpp
  src/linear_solver/stage_ldlt.cpp
  src/linear_solver/ma27_api.cpp
  src/io/scenario_json.cpp
  src/io/scenario_sections.cpp
  src/io/bay_json.cpp
  src/bay/stowage.cpp
  src/bay/bay_validation.cpp
  src/bay/move_order.cpp
  src/bay/bay_legs.cpp
  src/bay/plan_run.cpp
  src/bay/plan_totals.cpp
  src/bay/plan_merge.cpp
  src/bay/leg_outcome_json.cpp
  src/bay/leg_key.cpp
  src/bay/leg_journal.cpp
  src/bay/shard.cpp
  src/bay/target_rate.cpp
  src/io/plan_shard_json.cpp
  src/io/plan_output.cpp
  src/io/drives_json.cpp
  src/io/solution_json.cpp
  src/io/atomic_file.cpp
  src/io/output_directory.cpp
  src/io/staged_output_directory.cpp
  src/io/output_directory_lock.cpp
  src/io/json_fields.cpp
  src/io/solution_reader.cpp
  src/io/verification_json.cpp
  src/util/format.cpp
  src/util/sha256.cpp
  src/verify/drive_replay.cpp
  src/verify/planned_trajectory.cpp
  src/verify/clearance.cpp
  src/verify/replay_measures.cpp
  src/verify/replay_storage.cpp
  src/verify/time_replay.cpp
  src/verify/plan_resolution.cpp
  src/verify/verification_report.cpp
  src/pareto/continuation_chains.cpp
  src/pareto/chain_runner.cpp
  src/pareto/point_json.cpp
  src/util/worker_processes.cpp
  src/pareto/pareto_front.cpp
  src/pareto/sweep.cpp
  src/io/pareto_output.cpp
  src/report/gnuplot_figure.cpp
  src/report/pareto_figures.cpp
  src/report/plan_figures.cpp
  src/report/energy_shares.cpp
  src/report/energy_share_figure.cpp
  src/report/solution_figures.cpp
  src/report/convergence_figure.cpp
  src/report/animation.cpp
  src/report/html_report.cpp
  src/study/convergence_study.cpp
  src/io/convergence_output.cpp
  src/util/run_process.cpp
)
# The journal's key holds stsopt's version and the digest of its sources (generated at every
# build): other code solves its legs afresh.
set_source_files_properties(src/bay/leg_key.cpp PROPERTIES
  COMPILE_DEFINITIONS STSOPT_VERSION="${PROJECT_VERSION}")
add_custom_target(stsopt_source_digest
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/source_digest.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/source_digest.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/source_digest.h
  COMMENT "Digest of the library's sources (the journal's key)")
add_dependencies(stsopt stsopt_source_digest)
target_include_directories(stsopt
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(stsopt PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT nlohmann_json::nlohmann_json)
target_compile_options(stsopt PRIVATE -Wall -Wextra)
target_link_libraries(stsopt PRIVATE Boost::headers OpenSSL::Crypto
  ${AMD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY} ${LAPACKE_LIBRARY})
target_include_directories(stsopt PRIVATE ${SUITESPARSE_INCLUDE_DIR} ${LAPACKE_INCLUDE_DIR})

add_executable(stsopt_cli
  app/main.cpp
  app/cli_common.cpp
  app/solve_command.cpp
  app/backend_argument.cpp
  app/time_limit_argument.cpp
  app/discretization_arguments.cpp
  app/clearance_argument.cpp
  app/not_verified_advice.cpp
  app/solve_progress.cpp
  app/figure_arguments.cpp
  app/pareto_command.cpp
  app/convergence_command.cpp
  app/list_arguments.cpp
  app/progress_bar.cpp
  app/verify_command.cpp
  app/alpha_command.cpp
  app/option_suggestion.cpp
  app/sweep_eta.cpp
  app/plan_command.cpp
  app/plan_merge_command.cpp
  app/animate_command.cpp
  app/report_command.cpp
  app/staged_write.cpp
)
set_target_properties(stsopt_cli PROPERTIES OUTPUT_NAME stsopt)
target_link_libraries(stsopt_cli PRIVATE stsopt CLI11::CLI11)
target_compile_options(stsopt_cli PRIVATE -Wall -Wextra)

if(STSOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STSOPT_BUILD_PYTHON)
  # Debian's interpreter, whose python3-numpy the bindings' tests import (a python3 earlier on
  # PATH, e.g. pyenv's, has neither Debian's numpy nor its pybind11).
  if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bindings are for")
  endif()
  find_package(pybind11 CONFIG REQUIRED)
  # The library goes into a shared module.
  set_target_properties(stsopt PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()
if(STSOPT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(STSOPT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
include(cmake/install.cmake)
