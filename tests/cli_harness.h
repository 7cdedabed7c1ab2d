// Running the real stsopt binary from a test: a fresh folder per test, its exit code, streams
// and the files it wrote. Shared by the command-line tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

#include "stsopt/io.h"
#include "stsopt/scenario.h"

namespace stsopt::testing {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;  // -1: the process did not exit normally
  std::string out, err;
};

inline std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A built-in real preset as it was before its timed ends: one spatial phase (the paper's
// N 100, d 1, which --intervals may change) and no lifts, written to `path` as a scenario file.
inline void WriteSinglePhasePreset(const std::string& name, const fs::path& path) {
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(LoadScenario(name, &scenario, &error)) << error;
  scenario.discretization = DefaultDiscretization(kSpatialPhases);
  scenario.start.vertical_travel = scenario.end.vertical_travel = 0.0;
  WriteFile(path, ScenarioToJson(scenario));
}

// Single quotes keep the shell from interpreting anything; a quote itself becomes '\''.
inline std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Keeps empty fields ("a,,b" has three), unlike getline at the end of the line.
inline std::vector<std::string> SplitFields(const std::string& line, char separator = ',') {
  std::vector<std::string> fields;
  size_t begin = 0;
  for (size_t end; (end = line.find(separator, begin)) != std::string::npos; begin = end + 1)
    fields.push_back(line.substr(begin, end - begin));
  fields.push_back(line.substr(begin));
  return fields;
}

// A CSV file (pareto.csv, trajectory.csv) as rows of named fields.
inline std::vector<std::map<std::string, std::string>> ReadCsv(const fs::path& path) {
  const std::vector<std::string> lines = SplitLines(ReadFile(path));
  std::vector<std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  const std::vector<std::string> header = SplitFields(lines[0]);
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = SplitFields(lines[i]);
    EXPECT_EQ(fields.size(), header.size()) << lines[i];
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < header.size() && k < fields.size(); ++k) row[header[k]] = fields[k];
    rows.push_back(row);
  }
  return rows;
}

// Each test gets a fresh folder: the binary runs in root/work (so that even a default output
// folder would land there and be seen), and its streams and the test's inputs go in root.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/stsopt_test_cli.XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    root_ = pattern;
    work_ = root_ / "work";
    fs::create_directory(work_);
  }

  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  // `launcher` goes before the binary (e.g. a command that drops privileges).
  Result Run(const std::vector<std::string>& args,
             const std::vector<std::string>& launcher = {}) const {
    std::string command = "cd " + Quote(work_.string()) + " &&";
    for (const std::string& word : launcher) command += " " + Quote(word);
    command += " " + Quote(STSOPT_CLI);
    for (const std::string& arg : args) command += " " + Quote(arg);
    command += " >" + Quote((root_ / "stdout.txt").string()) + " 2>" +
               Quote((root_ / "stderr.txt").string()) + " </dev/null";
    Result result;
    const int status = std::system(command.c_str());
    if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    result.out = ReadFile(root_ / "stdout.txt");
    result.err = ReadFile(root_ / "stderr.txt");
    return result;
  }

  // Every file the binary left in its working folder, at any depth.
  std::vector<std::string> FilesWritten() const {
    std::vector<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(work_))
      if (!entry.is_directory()) files.push_back(entry.path().lexically_relative(work_).string());
    return files;
  }

  std::string Out() const { return (work_ / "out").string(); }

  fs::path root_, work_;
};

// Bad input: exit 2, each of `mentions` in the message (a mention may list alternatives
// separated by '|'), nothing on stdout, and nothing at all written, not even the --out folder.
inline void ExpectBadInput(const Result& result, const std::vector<std::string>& mentions,
                           const fs::path& work) {
  EXPECT_EQ(result.exit_code, 2) << "stderr: " << result.err;
  EXPECT_EQ(result.out, "");
  for (const std::string& mention : mentions) {
    bool found = false;
    std::istringstream alternatives(mention);
    for (std::string word; std::getline(alternatives, word, '|');)
      found = found || result.err.find(word) != std::string::npos;
    EXPECT_TRUE(found) << "stderr does not mention '" << mention << "': " << result.err;
  }
  EXPECT_TRUE(fs::is_empty(work)) << "something was written in " << work;
}

}  // namespace stsopt::testing
