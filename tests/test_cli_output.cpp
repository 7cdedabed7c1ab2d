// The output folder on the command line: one that cannot be written is found before solving,
// exits 5, names the path and the reason, and leaves nothing behind; and the pair of files in
// it, which verify refuses when they are not from the same run.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"

namespace stsopt::testing {
namespace {

constexpr int kExitOutputFailed = 5;

// Exit 5 with the reason, before any work: nothing on stdout (a solve at --print-level 5 would
// print IPOPT's banner there), and on stderr the error line alone (a sweep or study would print
// a progress line per alpha or case first).
void ExpectRefusedBeforeSolving(const Result& result, const std::vector<std::string>& mentions) {
  EXPECT_EQ(result.exit_code, kExitOutputFailed) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out.substr(0, 300);
  EXPECT_EQ(SplitLines(result.err).size(), 1u) << result.err;
  for (const std::string& mention : mentions)
    EXPECT_NE(result.err.find(mention), std::string::npos) << mention << ": " << result.err;
}

// The digest printed by coreutils' sha256sum, "" when it cannot be run.
std::string Sha256sum(const fs::path& file) {
  FILE* pipe = popen(("sha256sum " + Quote(file.string())).c_str(), "r");
  if (pipe == nullptr) return "";
  char line[256] = {};
  const bool got = std::fgets(line, sizeof(line), pipe) != nullptr;
  pclose(pipe);
  return got ? SplitFields(line, ' ')[0] : "";
}

class OutputFolderTest : public CliTest {
 protected:
  // A folder the binary may not write to. Root writes anywhere, so as root the binary runs
  // without the capabilities that bypass permissions (setpriv); where that cannot be had, an
  // empty launcher is returned and *usable is false.
  std::vector<std::string> LockedFolder(const fs::path& folder, bool* usable) {
    fs::create_directories(folder);
    chmod(folder.c_str(), 0555);
    std::vector<std::string> launcher;
    if (geteuid() == 0)
      launcher = {"setpriv", "--bounding-set=-dac_override,-dac_read_search"};
    std::string probe;
    for (const std::string& word : launcher) probe += Quote(word) + " ";
    probe += "sh -c " + Quote("test ! -w " + Quote(folder.string())) + " 2>/dev/null";
    *usable = std::system(probe.c_str()) == 0;
    return launcher;
  }
};

TEST_F(OutputFolderTest, SolveUnderAPlainFileExitsFiveBeforeSolving) {
  WriteFile(work_ / "plain", "not a folder\n");
  const Result result = Run({"solve", "paper", "--out", "plain/out", "--print-level", "5"});
  ExpectRefusedBeforeSolving(result, {"\"plain/out\"", "\"plain\"", "Not a directory"});
  EXPECT_EQ(FilesWritten(), std::vector<std::string>{"plain"});
}

TEST_F(OutputFolderTest, ParetoUnderAPlainFileExitsFiveBeforeTheSweep) {
  WriteFile(work_ / "plain", "not a folder\n");
  const Result result = Run({"pareto", "paper", "--alphas", "0.5,0.9", "--highlight", "0.5",
                             "--phases", "spatial", "--intervals", "20", "--jobs", "1", "--no-figures", "--out",
                             "plain/deeper/out"});
  ExpectRefusedBeforeSolving(result, {"\"plain/deeper/out\"", "\"plain\"", "Not a directory"});
  EXPECT_EQ(FilesWritten(), std::vector<std::string>{"plain"});
}

TEST_F(OutputFolderTest, ConvergenceIntoAPlainFileExitsFiveBeforeTheStudy) {
  WriteFile(work_ / "plain", "not a folder\n");
  const Result result = Run({"convergence", "paper", "--phases", "spatial", "--intervals", "20", "--degree", "1",
                             "--aux-degree", "1", "--grid", "uniform", "--jobs", "1",
                             "--no-figures", "--out", "plain"});
  ExpectRefusedBeforeSolving(result, {"\"plain\"", "Not a directory"});
  EXPECT_EQ(FilesWritten(), std::vector<std::string>{"plain"});
}

TEST_F(OutputFolderTest, BadInputIsStillReportedAsBadInput) {
  WriteFile(work_ / "plain", "not a folder\n");
  const Result result = Run({"solve", "paper", "--alpha", "1.5", "--out", "plain/out"});
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("alpha"), std::string::npos) << result.err;
}

TEST_F(OutputFolderTest, AnUnwritableFolderExitsFiveBeforeSolving) {
  bool usable = false;
  const std::vector<std::string> launcher = LockedFolder(work_ / "locked", &usable);
  if (!usable) GTEST_SKIP() << "cannot make a folder unwritable for the binary here";
  for (const char* out : {"locked", "locked/new/out"}) {
    SCOPED_TRACE(out);
    const Result result = Run({"solve", "paper", "--out", out, "--print-level", "5"}, launcher);
    ExpectRefusedBeforeSolving(result, {"\"" + std::string(out) + "\"", "Permission denied"});
  }
  const Result sweep = Run({"pareto", "paper", "--alphas", "0.5", "--highlight", "0.5",
                            "--phases", "spatial", "--intervals", "20", "--jobs", "1", "--no-figures", "--out",
                            "locked/sweep"},
                           launcher);
  ExpectRefusedBeforeSolving(sweep, {"\"locked/sweep\"", "\"locked\"", "Permission denied"});
  EXPECT_TRUE(fs::is_empty(work_ / "locked"));
  chmod((work_ / "locked").c_str(), 0755);
}

TEST_F(OutputFolderTest, VerifyWriteIntoAnUnwritableFolderExitsFive) {
  ASSERT_EQ(Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals", "10", "--out", "out", "--quiet",
                 "--no-verify"})
                .exit_code,
            0);
  const std::string before = ReadFile(work_ / "out" / "solution.json");
  bool usable = false;
  const std::vector<std::string> launcher = LockedFolder(work_ / "out", &usable);
  if (!usable) GTEST_SKIP() << "cannot make a folder unwritable for the binary here";
  const Result result = Run({"verify", "out", "--write"}, launcher);
  ExpectRefusedBeforeSolving(result, {"\"out\"", "Permission denied"});
  EXPECT_EQ(ReadFile(work_ / "out" / "solution.json"), before);
  // Reading alone still works there.
  EXPECT_EQ(Run({"verify", "out", "--quiet"}, launcher).exit_code, 4);
  chmod((work_ / "out").c_str(), 0755);
}

TEST_F(OutputFolderTest, VerifyRefusesAPairFromTwoRuns) {
  for (const char* alpha : {"0.5", "0.9"}) {
    ASSERT_EQ(Run({"solve", "--no-figures", "paper", "--phases", "spatial", "--intervals", "10", "--alpha", alpha, "--out",
                   std::string("alpha-") + alpha, "--quiet", "--no-verify"})
                  .exit_code,
              0);
  }
  // The digest is what sha256sum says: anyone can check a pair without stsopt.
  const std::string digest = Sha256sum(work_ / "alpha-0.9" / "trajectory.csv");
  ASSERT_EQ(digest.size(), 64u) << digest;
  EXPECT_NE(ReadFile(work_ / "alpha-0.9" / "solution.json")
                .find("\"trajectory_csv_sha256\": \"" + digest + "\""),
            std::string::npos) << digest;

  fs::copy_file(work_ / "alpha-0.9" / "trajectory.csv", work_ / "alpha-0.5" / "trajectory.csv",
                fs::copy_options::overwrite_existing);
  const std::string before = ReadFile(work_ / "alpha-0.5" / "solution.json");
  const Result result = Run({"verify", "alpha-0.5", "--write"});
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_NE(result.err.find("alpha-0.5/trajectory.csv: not the trajectory of "
                            "alpha-0.5/solution.json"), std::string::npos) << result.err;
  EXPECT_EQ(ReadFile(work_ / "alpha-0.5" / "solution.json"), before);
}

// A quick sweep of the paper at N 10, without replay or figures.
std::vector<std::string> QuickSweep(const std::string& alphas, const std::string& out) {
  return {"pareto", "paper", "--alphas", alphas, "--phases", "spatial", "--intervals", "10", "--jobs", "1",
          "--no-verify", "--no-figures", "--quiet", "--out", out};
}

std::vector<std::string> QuickSolve(const std::string& out) {
  std::vector<std::string> args{"solve", "paper", "--phases", "spatial", "--intervals", "10", "--no-verify",
                                "--no-figures", "--quiet"};
  if (!out.empty()) args.insert(args.end(), {"--out", out});
  return args;
}

// A solve after the demo's sweep must not land in the sweep's folder.
TEST_F(OutputFolderTest, SolveAndParetoHaveDistinctDefaultFolders) {
  ASSERT_EQ(Run(QuickSolve("")).exit_code, 0);
  std::vector<std::string> args = QuickSweep("0.5", "");
  args.resize(args.size() - 2);  // no --out
  ASSERT_EQ(Run(args).exit_code, 0);
  EXPECT_TRUE(fs::exists(work_ / "results" / "paper-alpha-0.50" / "solution.json"));
  EXPECT_TRUE(fs::exists(work_ / "results" / "paper" / "pareto.json"));
  EXPECT_FALSE(fs::exists(work_ / "results" / "paper" / "solution.json"));
}

// The second sweep's folder holds its own files only: alpha-0.30/ of the first is gone, and no
// temporary folder is left beside it.
TEST_F(OutputFolderTest, ARerunReplacesTheFolderAsAWhole) {
  ASSERT_EQ(Run(QuickSweep("0.3,0.5", "out")).exit_code, 0);
  ASSERT_TRUE(fs::exists(work_ / "out" / "alpha-0.30" / "solution.json"));
  ASSERT_EQ(Run(QuickSweep("0.5", "out")).exit_code, 0);
  EXPECT_FALSE(fs::exists(work_ / "out" / "alpha-0.30"));
  EXPECT_TRUE(fs::exists(work_ / "out" / "alpha-0.50" / "solution.json"));
  // A solve into the sweep's folder replaces the sweep too.
  ASSERT_EQ(Run(QuickSolve("out")).exit_code, 0);
  std::vector<std::string> files = FilesWritten();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"out/solution.json", "out/trajectory.csv"}));
}

// A failed solve writes nothing: the earlier results stay as they were.
TEST_F(OutputFolderTest, ARunThatFailsLeavesTheEarlierFolderAsItWas) {
  ASSERT_EQ(Run(QuickSolve("out")).exit_code, 0);
  const std::string before = ReadFile(work_ / "out" / "solution.json");
  std::vector<std::string> args = QuickSolve("out");
  args.insert(args.end(), {"--ipopt-option", "max_iter=3"});
  EXPECT_EQ(Run(args).exit_code, 3);
  EXPECT_EQ(ReadFile(work_ / "out" / "solution.json"), before);
  EXPECT_EQ(FilesWritten().size(), 2u);
}

// stsopt replaces its folders whole, so one holding anything else is refused before the solve,
// by solve and pareto alike, and left alone.
TEST_F(OutputFolderTest, AFolderWithOtherFilesIsRefusedBeforeSolving) {
  fs::create_directories(work_ / "thesis");
  WriteFile(work_ / "thesis" / "notes.txt", "mine\n");
  const Result solve = Run({"solve", "paper", "--out", "thesis", "--print-level", "5"});
  ExpectRefusedBeforeSolving(solve, {"\"thesis\"", "\"notes.txt\"", "did not write"});
  const Result sweep = Run({"pareto", "paper", "--alphas", "0.5", "--jobs", "1", "--out", "thesis"});
  ExpectRefusedBeforeSolving(sweep, {"\"thesis\"", "\"notes.txt\"", "did not write"});
  EXPECT_EQ(FilesWritten(), std::vector<std::string>{"thesis/notes.txt"});
  // Nor is the working folder replaced, even when it is empty.
  fs::remove_all(work_ / "thesis");
  ExpectRefusedBeforeSolving(Run({"solve", "paper", "--out", ".", "--print-level", "5"}),
                             {"\".\"", "working folder"});
}

}  // namespace
}  // namespace stsopt::testing
