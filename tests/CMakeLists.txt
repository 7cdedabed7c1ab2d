find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per component; each file below tests one thing.
function(stsopt_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE stsopt GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    STSOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STSOPT_CLI="$<TARGET_FILE:stsopt_cli>")
  add_dependencies(${name} stsopt_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The command line's own pieces, tested without running the binary.
set(test_cli_units_sources ${PROJECT_SOURCE_DIR}/app/sweep_eta.cpp
    ${PROJECT_SOURCE_DIR}/app/option_suggestion.cpp
    ${PROJECT_SOURCE_DIR}/app/not_verified_advice.cpp ${PROJECT_SOURCE_DIR}/app/cli_common.cpp
    ${PROJECT_SOURCE_DIR}/app/solve_progress.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  stsopt_test(${name} ${${name}_sources})
endforeach()
target_include_directories(test_cli_units PRIVATE ${PROJECT_SOURCE_DIR}/app)
