// Tasks in forked worker processes: every message arrives in order, from another process, and
// a worker that is killed or throws is reported as such.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

#include <csignal>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "util/worker_processes.h"

namespace stsopt {
namespace {

// --- worker processes ------------------------------------------------------------------------

TEST(WorkerProcesses, DeliverEveryMessageInOrderAndReportACrash) {
  std::map<int, std::vector<int>> received;
  std::map<int, std::string> failures;
  util::WorkerCallbacks callbacks;
  callbacks.run = [](int task, const util::Emit& emit) {
    // Each worker says which process it runs in: it must not be the test's.
    for (int k = 0; k < 3; ++k) emit(util::Json{{"task", task}, {"k", k}, {"pid", getpid()}});
    if (task == 2) std::raise(SIGKILL);
    if (task == 3) throw std::runtime_error("task three gave up");
  };
  const int parent = getpid();
  callbacks.on_message = [&](int task, const util::Json& message) {
    EXPECT_EQ(message["task"].get<int>(), task);
    EXPECT_NE(message["pid"].get<int>(), parent);
    received[task].push_back(message["k"].get<int>());
  };
  callbacks.on_failure = [&](int task, const std::string& failure) { failures[task] = failure; };
  util::RunInWorkerProcesses(5, 2, callbacks);

  for (int task = 0; task < 5; ++task) EXPECT_EQ(received[task], (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_NE(failures[2].find("signal 9"), std::string::npos) << failures[2];
  EXPECT_NE(failures[3].find("task three gave up"), std::string::npos) << failures[3];
}

// True when this process has no child left, running or unreaped.
bool NoChildProcessLeft() {
  errno = 0;
  return waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD;
}

// Tasks 1.. sleep far longer than the test may take; only task 0 says something at once.
util::WorkerCallbacks OneQuickTaskAndSleepers() {
  util::WorkerCallbacks callbacks;
  callbacks.run = [](int task, const util::Emit& emit) {
    if (task == 0) {
      emit(util::Json{{"task", task}});
      throw std::runtime_error("task zero failed");
    }
    sleep(20);
  };
  callbacks.on_message = [](int, const util::Json&) {};
  callbacks.on_failure = [](int, const std::string&) {};
  return callbacks;
}

TEST(WorkerProcesses, AnExceptionFromOnMessageIsTheCallersAndLeavesNoChild) {
  ASSERT_TRUE(NoChildProcessLeft());
  util::WorkerCallbacks callbacks = OneQuickTaskAndSleepers();
  std::vector<std::string> failures;
  callbacks.on_message = [](int, const util::Json&) {
    throw std::logic_error("the parent's own handler failed");
  };
  callbacks.on_failure = [&](int, const std::string& failure) { failures.push_back(failure); };
  const auto start = std::chrono::steady_clock::now();
  try {
    util::RunInWorkerProcesses(3, 3, callbacks);
    ADD_FAILURE() << "the exception from on_message was swallowed";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "the parent's own handler failed");
  }
  // Not misreported as the worker's fault.
  EXPECT_TRUE(failures.empty()) << failures.front();
  EXPECT_TRUE(NoChildProcessLeft());
  // The sleepers were killed, not waited for.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
}

TEST(WorkerProcesses, AnExceptionFromOnFailureLeavesNoChild) {
  ASSERT_TRUE(NoChildProcessLeft());
  util::WorkerCallbacks callbacks = OneQuickTaskAndSleepers();
  callbacks.on_failure = [](int task, const std::string& failure) {
    throw std::runtime_error("on_failure of task " + std::to_string(task) + ": " + failure);
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    util::RunInWorkerProcesses(4, 3, callbacks);
    ADD_FAILURE() << "the exception from on_failure was swallowed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("on_failure of task 0: worker process threw: task zero "
                                         "failed"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(NoChildProcessLeft());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
}

}  // namespace
}  // namespace stsopt
