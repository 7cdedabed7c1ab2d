// Tasks in forked worker processes: every message arrives in order, from another process, and
// a worker that is killed or throws is reported as such.
#include <unistd.h>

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

}  // namespace
}  // namespace stsopt
