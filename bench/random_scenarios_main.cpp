// Writes the random scenarios of seeds SEED..SEED+COUNT-1 (tests/random_scenarios.h) as
// scenario files, one per seed, for the random-scenario study (bench/random_study.py):
//   stsopt_random_scenarios SEED COUNT DIR   -> DIR/random-lab-7.json, ...; prints each path
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "random_scenarios.h"
#include "stsopt/io.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s SEED COUNT DIR\n", argv[0]);
    return 2;
  }
  char* end = nullptr;
  const unsigned long long first = std::strtoull(argv[1], &end, 10);
  if (*end != '\0') return std::fprintf(stderr, "SEED: not a number: %s\n", argv[1]), 2;
  const long count = std::strtol(argv[2], &end, 10);
  if (*end != '\0' || count < 1) return std::fprintf(stderr, "COUNT: must be >= 1\n"), 2;
  const std::string directory = argv[3];
  for (long i = 0; i < count; ++i) {
    const stsopt::Scenario scenario = stsopt::testing::RandomScenario(first + i);
    std::string error;
    // The study counts a refused file as the generator's fault, so none is written.
    if (!scenario.IsValid(&error)) {
      std::fprintf(stderr, "seed %llu: not valid: %s\n", first + i, error.c_str());
      return 1;
    }
    const std::string path = directory + "/" + scenario.name + ".json";
    std::ofstream out(path);
    out << stsopt::ScenarioToJson(scenario) << "\n";
    if (!out.good()) return std::fprintf(stderr, "%s: cannot write\n", path.c_str()), 1;
    std::printf("%llu %s\n", first + i, path.c_str());
  }
  return 0;
}
