// `stsopt plan`'s journal and shards with the real binary: a run killed with SIGKILL and rerun
// solves exactly the legs its journal lacks and writes what an uninterrupted run writes; a torn
// or damaged journal line is not trusted; shards merged equal one run, file for file.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace stsopt {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::WriteFile;

// Three moves, five legs, each a second or so: long enough to kill a run between two legs.
const std::string kBay = std::string(STSOPT_SOURCE_DIR) + "/tests/data/three_move_bay.json";

int CountLines(const fs::path& path) {
  const std::string text = ReadFile(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// plan.json without its timings (wall_s of the plan and of every leg): what must be equal.
nlohmann::json Untimed(const fs::path& plan_json) {
  nlohmann::json json = nlohmann::json::parse(ReadFile(plan_json));
  json.erase("wall_s");
  for (nlohmann::json& leg : json["legs"]) leg.erase("wall_s");
  return json;
}

// "stsopt plan: S legs solved, J taken from ...": {S, J}, {-1, -1} when missing.
std::pair<int, int> SolvedAndReused(const std::string& out) {
  std::smatch match;
  if (!std::regex_search(out, match, std::regex("(\\d+) legs solved, (\\d+) taken from")))
    return {-1, -1};
  return {std::stoi(match[1]), std::stoi(match[2])};
}

// Every file in `folder` (relative paths), at any depth.
std::vector<std::string> Files(const fs::path& folder) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (!entry.is_directory()) files.push_back(entry.path().lexically_relative(folder).string());
  std::sort(files.begin(), files.end());
  return files;
}

// The folders hold the same files, byte for byte, but for plan.json's timings and the journal
// (its lines are the same legs, in the order they finished, with their own wall times).
void ExpectSamePlanFolder(const fs::path& a, const fs::path& b) {
  ASSERT_EQ(Files(a), Files(b));
  for (const std::string& file : Files(a)) {
    if (file == "journal") continue;
    if (file == "plan.json") {
      EXPECT_EQ(Untimed(a / file), Untimed(b / file));
    } else {
      EXPECT_TRUE(ReadFile(a / file) == ReadFile(b / file)) << file << " differs";
    }
  }
  EXPECT_EQ(CountLines(a / "journal"), CountLines(b / "journal"));
}

class PlanJournal : public testing::CliTest {
 protected:
  std::vector<std::string> Plan(const std::string& out) const {
    return {"plan", kBay, "--alphas", "0.5,0.9", "--jobs", "1", "--no-figures", "--out", out};
  }
};

TEST_F(PlanJournal, AKilledRunRerunSolvesOnlyWhatItsJournalLacks) {
  const testing::Result clean = Run(Plan("clean"));
  ASSERT_EQ(clean.exit_code, 0) << clean.err;
  EXPECT_EQ(SolvedAndReused(clean.out), std::make_pair(10, 0)) << clean.out;
  EXPECT_EQ(CountLines(work_ / "clean" / "journal"), 10);

  // The same command, killed with SIGKILL once three legs are in its journal.
  const fs::path journal = work_ / "killed" / "journal";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(work_.c_str()) != 0) _exit(127);
    std::vector<std::string> args = Plan("killed");
    args.insert(args.begin(), STSOPT_CLI);
    args.push_back("--quiet");
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    execv(STSOPT_CLI, argv.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(fs::exists(journal) && CountLines(journal) >= 3) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  const int journalled = CountLines(journal);
  ASSERT_GE(journalled, 3);
  ASSERT_LT(journalled, 10);
  // Nothing half-written: the folder holds the journal, no results.
  EXPECT_EQ(Files(work_ / "killed"), std::vector<std::string>{"journal"});

  const testing::Result rerun = Run(Plan("killed"));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_EQ(SolvedAndReused(rerun.out), std::make_pair(10 - journalled, journalled)) << rerun.out;
  ExpectSamePlanFolder(work_ / "clean", work_ / "killed");
  // And once more: nothing left to solve.
  const testing::Result again = Run(Plan("killed"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(SolvedAndReused(again.out), std::make_pair(0, 10)) << again.out;
  ExpectSamePlanFolder(work_ / "clean", work_ / "killed");

  // A changed option is another key (test_leg_journal has them all): without verification every
  // leg's result differs (its "verified"), so each is solved again.
  std::vector<std::string> other = Plan("killed");
  other[3] = "0.5";
  other.push_back("--no-verify");
  const testing::Result unverified = Run(other);
  ASSERT_EQ(unverified.exit_code, 0) << unverified.err;
  EXPECT_EQ(SolvedAndReused(unverified.out), std::make_pair(5, 0)) << unverified.out;
}

// A torn last line (the tail a crash can leave) and a line with a changed byte are not trusted:
// their legs are solved again, and the plan is the clean run's.
TEST_F(PlanJournal, ATornOrDamagedLineIsIgnoredAndItsLegSolvedAgain) {
  std::vector<std::string> plan = Plan("clean");
  plan[3] = "0.5";
  const testing::Result clean = Run(plan);
  ASSERT_EQ(clean.exit_code, 0) << clean.err;
  fs::copy(work_ / "clean", work_ / "torn");
  const fs::path journal = work_ / "torn" / "journal";
  std::string text = ReadFile(journal);
  ASSERT_EQ(CountLines(journal), 5);
  text.resize(text.size() - 40);  // the last line, torn: no newline, a JSON cut short
  const size_t second = text.find('\n') + 1;
  const size_t digit = text.find("\"iterations\":", second) + 13;  // a number in line 2
  ASSERT_LT(digit, text.find('\n', second));
  text[digit] = text[digit] == '1' ? '2' : '1';
  WriteFile(journal, text);

  plan.back() = "torn";
  const testing::Result rerun = Run(plan);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_EQ(SolvedAndReused(rerun.out), std::make_pair(2, 3)) << rerun.out;
  EXPECT_NE(rerun.out.find("(2 damaged lines ignored)"), std::string::npos) << rerun.out;
  EXPECT_EQ(ReadFile(work_ / "clean" / "plan.csv"), ReadFile(work_ / "torn" / "plan.csv"));
  EXPECT_EQ(Untimed(work_ / "clean" / "plan.json"), Untimed(work_ / "torn" / "plan.json"));
  EXPECT_EQ(ReadFile(work_ / "clean" / "summary.md"), ReadFile(work_ / "torn" / "summary.md"));
  // Reported once: the rerun dropped the damaged lines, so the next run finds none, and every
  // leg in the journal.
  const testing::Result again = Run(plan);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(SolvedAndReused(again.out), std::make_pair(0, 5)) << again.out;
  EXPECT_EQ(again.out.find("damaged"), std::string::npos) << again.out;
  EXPECT_EQ(CountLines(work_ / "torn" / "journal"), 5);
}

// A journal that cannot take a leg (here: the file-size limit, EFBIG, as a full disk gives
// ENOSPC) stops the run with exit 5, naming the journal, and writes no results.
TEST_F(PlanJournal, AJournalWriteFailureExitsFive) {
  std::vector<std::string> plan = Plan("limited");
  plan[3] = "0.5";
  plan.push_back("--quiet");
  // 1 KiB: the lock file's line fits, a leg's journal line does not. SIGXFSZ ignored, so the
  // write fails with EFBIG rather than killing the run.
  const testing::Result result =
      Run(plan, {"bash", "-c", "trap '' XFSZ; ulimit -f 1; exec \"$@\"", "limit"});
  EXPECT_EQ(result.exit_code, 5) << result.err;
  EXPECT_NE(result.err.find("cannot append to the plan's journal \"limited/journal\""),
            std::string::npos) << result.err;
  EXPECT_NE(result.err.find("File too large"), std::string::npos) << result.err;
  EXPECT_EQ(Files(work_ / "limited"), std::vector<std::string>{"journal"});
  EXPECT_FALSE(fs::exists(work_ / "limited.stsopt-lock"));
}

// Shards, each in its own folder, merged: the files of one unsharded run (figures included).
TEST_F(PlanJournal, MergedShardsEqualOneRun) {
  std::vector<std::string> whole = Plan("whole");
  whole.erase(std::find(whole.begin(), whole.end(), "--no-figures"));
  const testing::Result one = Run(whole);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  // 8 shards for 6 (move, alpha) parts: shards 6 and 7 have none, and write their empty part.
  for (int count : {2, 3, 8}) {
    std::vector<std::string> merge = {"plan", "merge"};
    int legs = 0;
    for (int index = count - 1; index >= 0; --index) {  // any order
      const std::string out = "shards" + std::to_string(count) + "/" + std::to_string(index);
      std::vector<std::string> shard = Plan(out);
      shard.push_back("--shard");
      shard.push_back(std::to_string(index) + "/" + std::to_string(count));
      const testing::Result part = Run(shard);
      ASSERT_EQ(part.exit_code, 0) << part.err;
      const auto [solved, reused] = SolvedAndReused(part.out);
      EXPECT_EQ(reused, 0);
      // 6 moves over both alphas, dealt round: each shard 6 / count of them, 10 / count legs.
      EXPECT_GE(solved, 10 / count - 1) << part.out;
      EXPECT_LE(solved, 10 / count + 1) << part.out;
      legs += solved;
      EXPECT_EQ(Files(work_ / out),
                (std::vector<std::string>{"journal", "plan.csv", "shard.json"}));
      merge.push_back(out);
    }
    EXPECT_EQ(legs, 10);
    const std::string out = "merged" + std::to_string(count);
    merge.push_back("--out");
    merge.push_back(out);
    const testing::Result merged = Run(merge);
    ASSERT_EQ(merged.exit_code, 0) << merged.err;
    ExpectSamePlanFolder(work_ / "whole", work_ / out);
  }
  // A merge into a folder keeps its journal and adds the shards': merged2's 10 lines, then the
  // 3 shards' 10 more; a plain rerun there then takes every leg from it.
  ASSERT_EQ(CountLines(work_ / "merged2" / "journal"), 10);
  const testing::Result again = Run({"plan", "merge", "shards3/0", "shards3/1", "shards3/2",
                                     "--out", "merged2"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(CountLines(work_ / "merged2" / "journal"), 20);
  const testing::Result rerun = Run(Plan("merged2"));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_EQ(SolvedAndReused(rerun.out), std::make_pair(0, 10)) << rerun.out;

  // Refused, exit 2, naming why, writing nothing: a shard missing, one twice, another plan's.
  const auto refused = [&](const std::vector<std::string>& args, const std::string& why) {
    const testing::Result result = Run(args);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find(why), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(work_ / "refused"));
  };
  refused({"plan", "merge", "shards3/0", "shards3/2", "--out", "refused"}, "shard 1/3 missing");
  refused({"plan", "merge", "shards3/0", "shards3/1", "shards3/1", "shards3/2", "--out",
           "refused"}, "shard 1/3 is given twice");
  refused({"plan", "merge", "shards2/0", "shards3/1", "--out", "refused"}, "is shard 1/3");
  std::vector<std::string> other = Plan("other");
  other[3] = "0.5";
  other.insert(other.end(), {"--shard", "1/2"});
  ASSERT_EQ(Run(other).exit_code, 0);
  refused({"plan", "merge", "shards2/0", "other", "--out", "refused"}, "another plan");
  // A shard solved with another backend: its legs' keys, so its plan's, differ.
  std::vector<std::string> ldl = Plan("ldl");
  ldl.insert(ldl.end(), {"--shard", "1/2", "--backend", "ipopt-ldl"});
  ASSERT_EQ(Run(ldl).exit_code, 0);
  refused({"plan", "merge", "shards2/0", "ldl", "--out", "refused"}, "another plan");
  // A damaged shard.count is refused, field named, before it sizes anything (1e9 shards).
  fs::create_directory(work_ / "damaged");
  for (const std::string index : {"0", "1"}) {
    fs::copy(work_ / "shards2" / index, work_ / "damaged" / index, fs::copy_options::recursive);
    const fs::path shard_json = work_ / "damaged" / index / "shard.json";
    nlohmann::json json = nlohmann::json::parse(ReadFile(shard_json));
    json["shard"]["count"] = 1000000000;
    WriteFile(shard_json, json.dump());
  }
  refused({"plan", "merge", "damaged/0", "damaged/1", "--out", "refused"},
          "shard.count 1000000000 is more than the plan's 10 legs");
}

class PlanShardArguments : public testing::CliTest {};

TEST_F(PlanShardArguments, BadShardsAreRefusedWritingNothing) {
  for (const std::string& bad : {"3/2", "x", "1/0", "-1/2", "1/2/3", "1.0/2", "/2"}) {
    testing::ExpectBadInput(Run({"plan", kBay, "--shard", bad, "--out", "out"}), {"--shard"},
                            work_);
  }
  testing::ExpectBadInput(
      Run({"plan", kBay, "--shard", "0/2", "--target-moves-per-hour", "100", "--out", "out"}),
      {"--shard", "--target-moves-per-hour"}, work_);
}

}  // namespace
}  // namespace stsopt
