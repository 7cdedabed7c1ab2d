// Reading scenarios and writing solutions (JSON and CSV).
#pragma once

#include <string>

#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt {

// Parses a scenario from JSON text. Unknown or missing fields, wrong types and non-finite
// numbers are errors; `discretization` (and each of its fields), `limits.clearance` and `alpha`
// are optional. The result is also checked with Scenario::IsValid. On failure returns false and
// names the field in *error.
bool ParseScenario(const std::string& json_text, Scenario* scenario, std::string* error);

// "paper" gives the built-in scenario; anything else is read as a file path.
bool LoadScenario(const std::string& name_or_path, Scenario* scenario, std::string* error);

// The scenario in the schema ParseScenario reads.
std::string ScenarioToJson(const Scenario& scenario, int indent = 2);

// The trajectory's column names, in the order of solution.json and trajectory.csv.
const char* const* TrajectoryColumns(int* count);

// solution.json: status, objective, final time, energies, timing, scenario and trajectory.
std::string SolutionToJson(const Solution& solution, int indent = 2);
std::string TrajectoryToCsv(const Solution& solution);

// Writes DIR/solution.json and DIR/trajectory.csv, creating DIR; each file appears whole or
// not at all (written beside, then renamed).
bool WriteSolution(const std::string& directory, const Solution& solution, std::string* error);

// Writes `contents` to `path` atomically (temporary file in the same folder, then rename).
bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error);

}  // namespace stsopt
