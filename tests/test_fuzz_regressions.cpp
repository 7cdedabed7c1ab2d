// Every input under tests/data/fuzz-regressions/ once crashed, hung or exhausted memory in a
// reader of user files (found by `make fuzz`, or written by hand for a bug of the same kind);
// each file is named after what it reproduces. The readers must now refuse each with a message
// (fuzz/reader_entry_points.h aborts on a crash-free failure to say why). Run under
// `make test-sanitize` too, where a memory error in them is a failure as well.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "reader_entry_points.h"

namespace stsopt {
namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(STSOPT_SOURCE_DIR) / "tests/data/fuzz-regressions";

std::vector<fs::path> InputsOf(const std::string& reader) {
  std::vector<fs::path> inputs;
  for (const auto& entry : fs::directory_iterator(kRegressions / reader))
    if (entry.is_regular_file()) inputs.push_back(entry.path());
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

void ExpectEachRefused(const std::string& reader,
                       const std::function<bool(const std::string&)>& read) {
  const std::vector<fs::path> inputs = InputsOf(reader);
  EXPECT_FALSE(inputs.empty()) << "no inputs in " << (kRegressions / reader);
  for (const fs::path& input : inputs) {
    EXPECT_FALSE(read(testing::ReadFile(input))) << input.filename() << " was taken";
  }
}

TEST(FuzzRegressions, ScenarioReaderRefusesEach) {
  ExpectEachRefused("scenario", fuzz::ReadScenarioText);
}

TEST(FuzzRegressions, BayReaderRefusesEach) { ExpectEachRefused("bay", fuzz::ReadBayText); }

TEST(FuzzRegressions, SolutionReaderRefusesEach) {
  ExpectEachRefused("solution", fuzz::ReadSolutionText);
}

TEST(FuzzRegressions, SolutionDirectoryReaderRefusesEach) {
  char pattern[] = "/tmp/stsopt_test_fuzz.XXXXXX";
  ASSERT_NE(mkdtemp(pattern), nullptr);
  const std::string directory = pattern;
  ExpectEachRefused("solution_directory", [&directory](const std::string& input) {
    return fuzz::ReadSolutionDirectory(input, directory);
  });
  fs::remove_all(directory);
}

}  // namespace
}  // namespace stsopt
