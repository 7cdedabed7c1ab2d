// The scenarios built into the binary, by name: "paper" (src/scenario/scenario.cpp) and the
// real-scale presets of scenarios/*.json, which CMake compiles in
// (src/io/builtin_scenarios.cpp.in).
#pragma once

#include <vector>

namespace stsopt::io {

struct BuiltInScenario {
  const char* name;  // e.g. "megamax-load"
  const char* json;  // the file's text
};

const std::vector<BuiltInScenario>& BuiltInScenarios();

}  // namespace stsopt::io
