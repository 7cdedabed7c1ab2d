# libFuzzer targets for the readers of user files (README, "Robustness checks"); built by
# `make fuzz` with clang, -fsanitize=fuzzer,address,undefined.
foreach(fuzzer scenario_fuzzer bay_fuzzer solution_fuzzer solution_directory_fuzzer)
  add_executable(${fuzzer} ${fuzzer}.cpp reader_entry_points.cpp)
  target_link_libraries(${fuzzer} PRIVATE stsopt)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()
