// The journal's pieces in this process: LegKey changes with everything that can change a leg's
// result and nothing else; LegJournal reads back what it appended, exactly, and trusts no torn
// or altered line; the shard rule deals every leg to one shard and balances them.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bay/leg_key.h"
#include "bay/shard.h"
#include "cli_harness.h"
#include "stsopt/bay.h"
#include "stsopt/leg_journal.h"
#include "stsopt/plan.h"

namespace stsopt {
namespace {

namespace fs = std::filesystem;

const std::string kSmallBay = std::string(STSOPT_SOURCE_DIR) + "/tests/data/small_bay.json";

Scenario FirstLeg() {
  Bay bay;
  std::vector<BayLeg> legs;
  std::string error;
  EXPECT_TRUE(LoadBay(kSmallBay, &bay, &error)) << error;
  EXPECT_TRUE(PlanLegs(bay, &legs, &error)) << error;
  return legs.front().scenario;
}

TEST(LegKey, ChangesWithWhatChangesTheResultOnly) {
  const Scenario scenario = FirstLeg();
  const PlanOptions options;
  const std::string key = bay::LegKey(scenario, options);
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(key, bay::LegKey(scenario, options));
  std::set<std::string> keys = {key};
  const auto differs = [&](const Scenario& s, const PlanOptions& o, const char* what) {
    EXPECT_TRUE(keys.insert(bay::LegKey(s, o)).second) << what << " leaves the key as it was";
  };
  Scenario changed = scenario;
  changed.alpha += 0.1;
  differs(changed, options, "alpha");
  changed = scenario;
  changed.discretization.intervals += 1;
  differs(changed, options, "discretization.intervals");
  changed = scenario;
  changed.crane.payload_mass += 1.0;
  differs(changed, options, "payload_mass");
  PlanOptions other = options;
  other.solve.backend = Backend::kIpoptLdl;
  differs(scenario, other, "backend");
  other = options;
  other.solve.tolerance *= 10;
  differs(scenario, other, "tolerance");
  other = options;
  other.solve.complementarity_tolerance *= 10;
  differs(scenario, other, "complementarity_tolerance");
  other = options;
  other.solve.max_iterations = 100;
  differs(scenario, other, "max_iterations");
  other = options;
  other.solve.ipopt_options["mu_strategy"] = "monotone";
  differs(scenario, other, "ipopt_options");
  other = options;
  other.verify = false;
  differs(scenario, other, "verify");
  // How the plan runs is not the leg's problem.
  other = options;
  other.jobs = 7;
  other.shard = {1, 2};
  other.solve.time_limit = 30.0;
  other.solve.print_level = 5;
  EXPECT_EQ(bay::LegKey(scenario, other), key);
}

LegResult SomeLeg(double time) {
  LegResult leg;
  leg.status = SolveStatus::kConverged;
  leg.solver_status = "Solve_Succeeded";
  leg.verified = true;
  leg.time = time;
  leg.energy = -0.1 / 3.0;  // no short decimal: only an exact write reads back equal
  leg.peak_power = 1.0e6 / 7.0;
  leg.iterations = 42;
  leg.wall_time = 0.5;
  leg.path = {{0.1, 0.2}, {1.0 / 3.0, 2.0 / 3.0}};
  return leg;
}

class LegJournalFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/stsopt_test_journal.XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    folder_ = pattern;
    path_ = (folder_ / kLegJournalName).string();
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
  std::string path_;
};

int CountLines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST_F(LegJournalFile, ReadsBackWhatItAppendedExactly) {
  std::string error;
  {
    LegJournal journal;
    ASSERT_TRUE(journal.Open(path_, &error)) << error;
    EXPECT_EQ(journal.entries(), 0);
    ASSERT_TRUE(journal.Append("a", SomeLeg(std::sqrt(2.0)), &error)) << error;
    ASSERT_TRUE(journal.Append("b", SomeLeg(3.0), &error)) << error;
  }
  LegJournal journal;
  ASSERT_TRUE(journal.Open(path_, &error)) << error;
  EXPECT_EQ(journal.entries(), 2);
  EXPECT_EQ(journal.damaged_lines(), 0);
  LegResult leg;
  leg.box = "kept";  // the leg's own fields are the caller's
  ASSERT_TRUE(journal.Find("a", &leg));
  const LegResult expected = SomeLeg(std::sqrt(2.0));
  EXPECT_EQ(leg.box, "kept");
  EXPECT_EQ(leg.time, expected.time);
  EXPECT_EQ(leg.energy, expected.energy);
  EXPECT_EQ(leg.peak_power, expected.peak_power);
  EXPECT_EQ(leg.path, expected.path);
  EXPECT_EQ(leg.iterations, 42);
  EXPECT_TRUE(leg.verified);
  EXPECT_FALSE(journal.Find("c", &leg));
}

TEST_F(LegJournalFile, TrustsNoTornOrAlteredLine) {
  std::string error;
  {
    LegJournal journal;
    ASSERT_TRUE(journal.Open(path_, &error)) << error;
    for (const char* key : {"a", "b", "c"})
      ASSERT_TRUE(journal.Append(key, SomeLeg(1.0), &error)) << error;
  }
  std::string text = testing::ReadFile(path_);
  const size_t b = text.find("\"key\":\"b\"");
  ASSERT_NE(b, std::string::npos);
  text[text.find("\"time\":1", b) + 7] = '2';  // b's time, 2 instead of 1: its digest fails
  text.resize(text.size() - 10);               // c's line torn
  testing::WriteFile(path_, text);
  {
    LegJournal journal;
    ASSERT_TRUE(journal.Open(path_, &error)) << error;
    EXPECT_EQ(journal.entries(), 1);
    EXPECT_EQ(journal.damaged_lines(), 2);
    LegResult leg;
    EXPECT_TRUE(journal.Find("a", &leg));
    EXPECT_FALSE(journal.Find("b", &leg));
    EXPECT_FALSE(journal.Find("c", &leg));
    // The torn line is closed first: what follows is a line of its own.
    ASSERT_TRUE(journal.Append("c", SomeLeg(1.0), &error)) << error;
  }
  LegJournal journal;
  ASSERT_TRUE(journal.Open(path_, &error)) << error;
  EXPECT_EQ(journal.entries(), 2);
  // The damaged lines were dropped when they were found: reported once, not on every rerun.
  EXPECT_EQ(journal.damaged_lines(), 0);
  EXPECT_EQ(CountLines(testing::ReadFile(path_)), 2);
  LegResult leg;
  EXPECT_TRUE(journal.Find("a", &leg));
  EXPECT_TRUE(journal.Find("c", &leg));
}

// Where no hard link can be made (here: the name is taken, as it is on a file system without
// links, or across two), KeepIn copies the journal: the same bytes, a file of its own.
TEST_F(LegJournalFile, KeepInCopiesWhereItCannotLink) {
  std::string error;
  LegJournal journal;
  ASSERT_TRUE(journal.Open(path_, &error)) << error;
  ASSERT_TRUE(journal.Append("a", SomeLeg(1.0), &error)) << error;
  const fs::path staging = folder_ / "staging";
  fs::create_directory(staging);
  const fs::path kept = staging / kLegJournalName;
  testing::WriteFile(kept, "a stale journal\n");
  ASSERT_TRUE(journal.KeepIn(staging.string(), &error)) << error;
  EXPECT_EQ(testing::ReadFile(kept), testing::ReadFile(path_));
  EXPECT_FALSE(fs::equivalent(kept, path_));
  ASSERT_TRUE(journal.Append("b", SomeLeg(2.0), &error)) << error;
  EXPECT_EQ(CountLines(testing::ReadFile(kept)), 1);  // a copy: the journal's later lines not in it
  // And where it can link, one file: the later lines are in it.
  const fs::path linked = folder_ / "linked";
  fs::create_directory(linked);
  ASSERT_TRUE(journal.KeepIn(linked.string(), &error)) << error;
  EXPECT_TRUE(fs::equivalent(linked / kLegJournalName, path_));
  // Across file systems (when /dev/shm is another one): link(2) fails with EXDEV, copied.
  char shm_pattern[] = "/dev/shm/stsopt_test_journal.XXXXXX";
  if (fs::is_directory("/dev/shm") && mkdtemp(shm_pattern) != nullptr) {
    const fs::path other(shm_pattern);
    ASSERT_TRUE(journal.KeepIn(other.string(), &error)) << error;
    EXPECT_EQ(testing::ReadFile(other / kLegJournalName), testing::ReadFile(path_));
    fs::remove_all(other);
  }
}

TEST(LegJournal, KeepsOnlyWhatARerunWouldReproduce) {
  LegResult leg = SomeLeg(1.0);
  EXPECT_TRUE(Journalled(leg));
  leg.status = SolveStatus::kIterationLimit;
  EXPECT_TRUE(Journalled(leg));
  leg.status = SolveStatus::kTimeLimit;
  EXPECT_FALSE(Journalled(leg));
  leg.status = SolveStatus::kFailed;
  leg.solver_status = "Worker_Failed";
  EXPECT_FALSE(Journalled(leg));
}

TEST(PlanShard, ReadsIOfNAndNothingElse) {
  PlanShard shard;
  std::string error;
  ASSERT_TRUE(ParsePlanShard("2/8", &shard, &error)) << error;
  EXPECT_EQ(shard.index, 2);
  EXPECT_EQ(shard.count, 8);
  for (const char* bad : {"8/8", "x", "1/0", "-1/2", "1/2/3", "1.0/2", "/2", "1/", " 1/2"}) {
    EXPECT_FALSE(ParsePlanShard(bad, &shard, &error)) << bad;
    EXPECT_EQ(error.rfind("shard: ", 0), 0u) << error;
  }
}

// A bay of 31 moves (PlanLegs' 61 legs: move 0 laden, then each move's empty leg to its pick
// and its laden one) at 3 alphas in 8 shards: every leg in exactly one shard, a move's two legs
// together. Moves per shard differ by one at most, so legs by that move's two, plus one for each
// alpha's move 0, which has its laden leg only.
TEST(PlanShard, DealsEveryLegToOneShardAndBalances) {
  const int moves = 31, count = 8, alphas = 3;
  std::vector<int> leg_moves = {0};
  for (int move = 1; move < moves; ++move) leg_moves.insert(leg_moves.end(), {move, move});
  std::vector<int> per_shard(count, 0);
  for (int alpha = 0; alpha < alphas; ++alpha) {
    for (size_t leg = 0; leg < leg_moves.size(); ++leg) {
      const int shard = bay::ShardOfLeg(alpha, leg_moves[leg], moves, count);
      ASSERT_GE(shard, 0);
      ASSERT_LT(shard, count);
      if (leg > 0 && leg_moves[leg] == leg_moves[leg - 1])
        EXPECT_EQ(shard, bay::ShardOfLeg(alpha, leg_moves[leg - 1], moves, count));
      ++per_shard[shard];
    }
  }
  int total = 0;
  for (int n : per_shard) total += n;
  EXPECT_EQ(total, alphas * 61);
  const auto [fewest, most] = std::minmax_element(per_shard.begin(), per_shard.end());
  EXPECT_LE(*most - *fewest, 2 + 1) << "shards of " << *fewest << " to " << *most << " legs";
}

// The rule itself, against an independent enumeration: deal the (alpha, move) units in the
// files' order, alpha by alpha, move by move, to shards 0, 1, ..., N-1, 0, 1, ... as cards are
// dealt; each unit's shard must be ShardOfLeg's. N even, odd, prime, 1, more than the units.
TEST(PlanShard, TheRuleDealsAlphaMoveUnitsRoundRobin) {
  for (const int moves : {1, 5, 31}) {
    for (const int alphas : {1, 3}) {
      for (const int count : {1, 2, 3, 7, 8, 200}) {
        int dealt_to = 0;
        std::vector<int> units_per_shard(count, 0);
        for (int alpha = 0; alpha < alphas; ++alpha) {
          for (int move = 0; move < moves; ++move) {
            EXPECT_EQ(bay::ShardOfLeg(alpha, move, moves, count), dealt_to)
                << "alpha " << alpha << ", move " << move << " of " << moves << ", N " << count;
            ++units_per_shard[dealt_to];
            dealt_to = dealt_to + 1 == count ? 0 : dealt_to + 1;
          }
        }
        const auto [fewest, most] =
            std::minmax_element(units_per_shard.begin(), units_per_shard.end());
        EXPECT_LE(*most - *fewest, 1);  // balanced to one move
      }
    }
  }
  // Past int: the product is taken in 64 bits (200 alphas of 20 million moves is 4e9 units).
  EXPECT_EQ(bay::ShardOfLeg(199, 19999999, 20000000, 7),
            static_cast<int>((199LL * 20000000 + 19999999) % 7));
}

// Task t = alpha index * legs + leg, and back, as the files order them.
TEST(PlanShard, TaskIndexAndPlaceAreEachOthersInverse) {
  for (const int legs : {1, 5, 61}) {
    int task = 0;
    for (int alpha = 0; alpha < 4; ++alpha) {
      for (int leg = 0; leg < legs; ++leg, ++task) {
        EXPECT_EQ(bay::TaskIndex(alpha, leg, legs), task);
        const bay::TaskPlace place = bay::PlaceOfTask(task, legs);
        EXPECT_EQ(place.alpha_index, alpha);
        EXPECT_EQ(place.leg, leg);
      }
    }
  }
}

}  // namespace
}  // namespace stsopt
