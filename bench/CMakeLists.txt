find_package(benchmark REQUIRED)
add_executable(stsopt_bench solve_benchmark.cpp pareto_benchmark.cpp real_scale_benchmark.cpp
  kkt_benchmark.cpp stage_ldlt_benchmark.cpp plan_benchmark.cpp)
# IPOPT: the stage LDL^T benchmark records IPOPT's MA27 calls (HSLLoader.h)
target_link_libraries(stsopt_bench PRIVATE stsopt benchmark::benchmark PkgConfig::IPOPT)
target_compile_definitions(stsopt_bench PRIVATE STSOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# src/: the linear_solver statistics and factorizations; tests/: the stage KKT matrices
target_include_directories(stsopt_bench PRIVATE ${PROJECT_SOURCE_DIR}/src
  ${PROJECT_SOURCE_DIR}/tests)

# The random-scenario study's scenario files (`make study-random`, README "Robustness checks"):
# the tests' generator, not run by `make test`.
add_executable(stsopt_random_scenarios random_scenarios_main.cpp
  ${PROJECT_SOURCE_DIR}/tests/random_scenarios.cpp)
target_link_libraries(stsopt_random_scenarios PRIVATE stsopt)
target_include_directories(stsopt_random_scenarios PRIVATE ${PROJECT_SOURCE_DIR}/tests)
