#include "reader_entry_points.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "stsopt/bay.h"
#include "stsopt/io.h"

namespace stsopt::fuzz {
namespace {

// A broken promise of the reader: report it and abort, so that the fuzzer keeps the input.
[[noreturn]] void Broken(const std::string& what) {
  std::fprintf(stderr, "reader_entry_points: %s\n", what.c_str());
  std::abort();
}

bool Refused(const std::string& reader, const std::string& error) {
  if (error.empty()) Broken(reader + " refused an input without saying why");
  return false;
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << text;
  if (!file) Broken("cannot write " + path);
}

}  // namespace

bool ReadScenarioText(const std::string& text) {
  Scenario scenario;
  std::string error;
  if (!ParseScenario(text, &scenario, &error)) return Refused("ParseScenario", error);
  const std::string written = ScenarioToJson(scenario);
  Scenario again;
  if (!ParseScenario(written, &again, &error)) {
    Broken("a scenario it read does not read back from ScenarioToJson: " + error);
  }
  if (ScenarioToJson(again) != written) Broken("ScenarioToJson changed on a round trip");
  return true;
}

bool ReadBayText(const std::string& text) {
  Bay bay;
  std::string error;
  if (!ParseBay(text, &bay, &error)) return Refused("ParseBay", error);
  std::vector<BayLeg> legs;
  std::vector<ResolvedMove> moves;
  if (!ResolveMoves(bay, &moves, &error) || !PlanLegs(bay, &legs, &error))
    Broken("a bay ParseBay took has no legs: " + error);
  if (legs.size() != 2 * moves.size() - 1) Broken("a bay's legs are not 2n - 1 of n moves");
  for (const BayLeg& leg : legs) {
    Scenario again;
    if (!ParseScenario(ScenarioToJson(leg.scenario), &again, &error))
      Broken("a leg's scenario does not read back from ScenarioToJson: " + error);
  }
  return true;
}

bool ReadSolutionText(const std::string& text) {
  Solution solution;
  std::string error;
  if (!ParseSolution(text, &solution, &error)) return Refused("ParseSolution", error);
  return true;
}

bool ReadSolutionDirectory(const std::string& input, const std::string& directory) {
  const size_t split = input.find(kTrajectorySeparator);
  const std::string separator = kTrajectorySeparator;
  WriteFile(SolutionJsonPath(directory), input.substr(0, split));
  WriteFile(TrajectoryCsvPath(directory),
            split == std::string::npos ? "" : input.substr(split + separator.size()));
  Solution solution;
  std::string error;
  if (!ReadSolution(directory, &solution, &error)) return Refused("ReadSolution", error);
  return true;
}

}  // namespace stsopt::fuzz
