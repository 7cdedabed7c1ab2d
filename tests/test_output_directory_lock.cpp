// Two runs writing one output folder: the second is refused, exit 5, naming the folder and the
// first run's pid; the lock goes with the run that held it, however that run ends.
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "stsopt/output_directory_lock.h"

namespace stsopt {
namespace {

namespace fs = std::filesystem;

using testing::ReadFile;

class OutputDirectoryLockTest : public testing::CliTest {
 protected:
  // The binary started in the background in work_, its streams discarded; returns its pid.
  pid_t Start(const std::vector<std::string>& args) const {
    std::vector<std::string> words{STSOPT_CLI};
    words.insert(words.end(), args.begin(), args.end());
    const pid_t pid = fork();
    if (pid == 0) {
      std::vector<char*> argv;
      for (const std::string& word : words) argv.push_back(const_cast<char*>(word.c_str()));
      argv.push_back(nullptr);
      const int null = open("/dev/null", O_RDWR);
      dup2(null, STDIN_FILENO);
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
      if (chdir(work_.c_str()) == 0) execv(STSOPT_CLI, argv.data());
      _exit(127);
    }
    return pid;
  }

  // Waits until `lock` names `pid` (the run has taken it); false after a minute.
  static bool WaitUntilLockedBy(const fs::path& lock, pid_t pid) {
    const std::string expected = "pid " + std::to_string(pid) + ",";
    for (int tick = 0; tick < 600; ++tick) {
      if (ReadFile(lock).rfind(expected, 0) == 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }

  static int ExitCodeOf(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path LockFile() const { return work_ / "out.stsopt-lock"; }

  // A process takes the lock, makes a child with `fork_child` (still running, asleep, when its
  // parent is killed) and waits; the lock holds while it lives and goes when it is killed.
  void ExpectTheLockGoesWithItsHolderNotItsChild(pid_t (*fork_child)()) const {
    const pid_t holder = fork();
    if (holder == 0) {
      OutputDirectoryLock lock(Out());
      std::string ignored;
      if (!lock.Acquire("holder", &ignored)) _exit(1);
      if (fork_child() == 0) {
        // A worker still solving; off the test's streams, which ctest waits to see closed.
        const int null = open("/dev/null", O_RDWR);
        dup2(null, STDOUT_FILENO);
        dup2(null, STDERR_FILENO);
        sleep(5);
        _exit(0);
      }
      pause();  // until killed
      _exit(0);
    }
    ASSERT_TRUE(WaitUntilLockedBy(LockFile(), holder));
    std::string error;
    OutputDirectoryLock while_held(Out());
    EXPECT_FALSE(while_held.Acquire("test", &error));  // the child closing its copy kept it
    kill(holder, SIGKILL);
    ExitCodeOf(holder);
    OutputDirectoryLock after(Out());
    EXPECT_TRUE(after.Acquire("test", &error)) << error;  // the sleeping child holds nothing
  }
};

TEST_F(OutputDirectoryLockTest, ASecondLockOnTheSameFolderIsRefusedUntilTheFirstIsReleased) {
  std::string error;
  OutputDirectoryLock first(Out());
  ASSERT_TRUE(first.Acquire("stsopt solve", &error)) << error;
  EXPECT_EQ(first.lock_path(), LockFile().string());
  EXPECT_EQ(ReadFile(LockFile()), "pid " + std::to_string(getpid()) + ", stsopt solve\n");

  OutputDirectoryLock second(Out());  // the same process: refused all the same
  EXPECT_FALSE(second.Acquire("stsopt pareto", &error));
  EXPECT_NE(error.find("another stsopt run (pid " + std::to_string(getpid()) + ", stsopt solve)"),
            std::string::npos) << error;
  EXPECT_NE(error.find("\"" + Out() + "\""), std::string::npos) << error;

  first.Release();
  EXPECT_FALSE(fs::exists(LockFile()));  // no litter after a run
  EXPECT_TRUE(second.Acquire("stsopt pareto", &error)) << error;
}

TEST_F(OutputDirectoryLockTest, TheParentsMadeForTheLockGoWithIt) {
  std::string error;
  {
    OutputDirectoryLock lock((work_ / "results" / "paper" / "out").string());
    ASSERT_TRUE(lock.Acquire("stsopt solve", &error)) << error;
    EXPECT_TRUE(fs::exists(work_ / "results" / "paper" / "out.stsopt-lock"));
  }
  EXPECT_TRUE(fs::is_empty(work_));  // a run that wrote nothing leaves nothing
}

TEST_F(OutputDirectoryLockTest, AForkedChildDoesNotKeepTheLock) {
  // What pareto's workers do: fork. When the parent dies, its lock must go, even while a
  // child still runs; and a child closing its copy must not release the parent's lock.
  ExpectTheLockGoesWithItsHolderNotItsChild([] { return fork(); });
}

// The race that made the test above flaky, made certain: a child that has not run any fork
// handler yet (here: one that never runs them, forked by the raw system call) still shares the
// lock file's open description. The lock must go with its holder all the same.
TEST_F(OutputDirectoryLockTest, AChildThatRanNoForkHandlerDoesNotKeepTheLock) {
  ExpectTheLockGoesWithItsHolderNotItsChild(
      [] { return static_cast<pid_t>(syscall(SYS_clone, SIGCHLD, 0, 0, 0, 0)); });
}

TEST_F(OutputDirectoryLockTest, EveryCommandThatWritesIsRefusedWhileAnotherRunHoldsTheFolder) {
  std::string error;
  OutputDirectoryLock other(Out());
  ASSERT_TRUE(other.Acquire("stsopt pareto", &error)) << error;
  const std::string pid = std::to_string(getpid());
  const std::vector<std::vector<std::string>> commands{
      {"solve", "paper", "--phases", "spatial", "--intervals", "10", "--out", "out"},
      {"pareto", "paper", "--alphas", "0.5", "--phases", "spatial", "--intervals", "10", "--jobs", "1", "--out", "out"},
      {"convergence", "paper", "--phases", "spatial", "--intervals", "10", "--degree", "1", "--aux-degree", "1",
       "--grid", "uniform", "--jobs", "1", "--out", "out"}};
  for (const std::vector<std::string>& command : commands) {
    const testing::Result result = Run(command);
    EXPECT_EQ(result.exit_code, 5) << command[0] << ": " << result.err;
    EXPECT_NE(result.err.find("another stsopt run (pid " + pid + ", stsopt pareto) is writing "
                              "the output folder \"out\""),
              std::string::npos) << command[0] << ": " << result.err;
    EXPECT_EQ(result.out, "") << command[0];
    EXPECT_FALSE(fs::exists(work_ / "out")) << command[0] << " wrote its folder";
  }
}

TEST_F(OutputDirectoryLockTest, VerifyWriteIsRefusedWhileAnotherRunHoldsTheFolder) {
  ASSERT_EQ(Run({"solve", "paper", "--phases", "spatial", "--intervals", "10", "--no-figures", "--out", "out"}).exit_code,
            4);  // the paper at N 10 is under-resolved: written, not verified
  const std::string before = ReadFile(work_ / "out" / "solution.json");
  std::string error;
  OutputDirectoryLock other(Out());
  ASSERT_TRUE(other.Acquire("stsopt solve", &error)) << error;
  // The folder, or its solution.json: the folder written either way, so the one locked.
  for (const std::string& given : {std::string("out"), std::string("out/solution.json")}) {
    const testing::Result result = Run({"verify", given, "--write"});
    EXPECT_EQ(result.exit_code, 5) << given << ": " << result.err;
    EXPECT_NE(result.err.find("another stsopt run"), std::string::npos) << result.err;
    EXPECT_EQ(ReadFile(work_ / "out" / "solution.json"), before) << given;
  }
}

// Two real runs: the second is refused while the first runs, and a run after it succeeds.
TEST_F(OutputDirectoryLockTest, ASecondRunIsRefusedWhileTheFirstRunsAndARunAfterItSucceeds) {
  const pid_t first = Start({"pareto", "paper", "--alphas", "0.1:0.1:0.9", "--phases", "spatial", "--intervals", "20",
                             "--jobs", "2", "--no-verify", "--no-figures", "--out", "out"});
  ASSERT_TRUE(WaitUntilLockedBy(LockFile(), first));
  const testing::Result second = Run({"solve", "paper", "--phases", "spatial", "--intervals", "10", "--out", "out"});
  EXPECT_EQ(second.exit_code, 5) << second.err;
  EXPECT_NE(second.err.find("another stsopt run (pid " + std::to_string(first) +
                            ", stsopt pareto) is writing the output folder \"out\""),
            std::string::npos) << second.err;
  EXPECT_EQ(ExitCodeOf(first), 0);
  EXPECT_TRUE(fs::exists(work_ / "out" / "pareto.csv"));
  EXPECT_FALSE(fs::exists(LockFile()));

  const testing::Result after = Run({"solve", "paper", "--phases", "spatial", "--intervals", "10", "--no-verify",
                                     "--no-figures", "--out", "out"});
  EXPECT_EQ(after.exit_code, 0) << after.err;
  EXPECT_TRUE(fs::exists(work_ / "out" / "solution.json"));
  EXPECT_FALSE(fs::exists(LockFile()));
}

// A run killed mid-sweep (its workers still solving) leaves no lock that refuses the next run.
TEST_F(OutputDirectoryLockTest, AKilledRunLeavesNoStaleLock) {
  // --cold: every alpha is a chain of its own, on a worker from the start.
  const pid_t killed = Start({"pareto", "paper", "--alphas", "0.1:0.1:0.9", "--cold", "--jobs",
                              "2", "--no-figures", "--out", "out"});
  ASSERT_TRUE(WaitUntilLockedBy(LockFile(), killed));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // its workers are started
  kill(killed, SIGKILL);
  ExitCodeOf(killed);
  const testing::Result after = Run({"solve", "paper", "--phases", "spatial", "--intervals", "10", "--no-verify",
                                     "--no-figures", "--out", "out"});
  EXPECT_EQ(after.exit_code, 0) << after.err;
  EXPECT_FALSE(fs::exists(LockFile()));  // the killed run's file, reused and removed
}

}  // namespace
}  // namespace stsopt
