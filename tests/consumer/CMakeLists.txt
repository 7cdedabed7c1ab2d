# A project of its own that uses an installed stsopt, as a user's would (tests/install_test.sh).
cmake_minimum_required(VERSION 3.18)
project(stsopt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(stsopt 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE stsopt::stsopt)
