// What the fuzzers (and tests/test_fuzz_regressions.cpp, on the crashes they found) feed the
// readers of user files. Each returns whether the reader took the input; a refusal must come
// with a message, and anything else (a crash, a sanitizer report, a broken round trip) aborts.
#pragma once

#include <string>

namespace stsopt::fuzz {

// A scenario file's text: ParseScenario (JSON -> Scenario, then Scenario::IsValid). What it
// takes must survive ScenarioToJson and ParseScenario again, unchanged.
bool ReadScenarioText(const std::string& text);

// A bay file's text: ParseBay (JSON -> Bay, BayIsValid: the bay's fields, then every leg).
// What it takes must give PlanLegs' 2n - 1 legs, each of which writes and reads back as a
// scenario (ScenarioToJson, ParseScenario).
bool ReadBayText(const std::string& text);

// A solution.json's text: ParseSolution (scenario, summary, NLP point checked against the
// scenario's transcription, the trajectory recomputed from it).
bool ReadSolutionText(const std::string& text);

// What `stsopt verify DIR` reads: ReadSolution of a folder holding solution.json and
// trajectory.csv. `input` is both files, solution.json first, split at the first
// kTrajectorySeparator (none: an empty trajectory.csv). `directory` must exist; both files are
// (over)written in it.
inline constexpr const char kTrajectorySeparator[] = "\n--- trajectory.csv ---\n";
bool ReadSolutionDirectory(const std::string& input, const std::string& directory);

}  // namespace stsopt::fuzz
