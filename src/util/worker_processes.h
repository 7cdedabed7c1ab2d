// Running independent tasks in forked worker processes, results coming back as JSON lines.
// Processes, not threads: IPOPT 3.11's MUMPS interface is not safe to run in several threads.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace stsopt::util {

using Json = nlohmann::ordered_json;
using Emit = std::function<void(const Json& message)>;

struct WorkerCallbacks {
  // Runs in the worker process; every emitted message reaches on_message in this process.
  std::function<void(int task, const Emit& emit)> run;
  std::function<void(int task, const Json& message)> on_message;
  // The worker died, exited non-zero, threw, or sent something unreadable.
  std::function<void(int task, const std::string& failure)> on_failure;
};

// Runs tasks 0..task_count-1, at most `jobs` at a time, each in a process of its own, and
// returns when all have ended. Messages of one task arrive in the order they were emitted.
// An exception from on_message or on_failure propagates unchanged, after every worker still
// running has been killed and reaped.
void RunInWorkerProcesses(int task_count, int jobs, const WorkerCallbacks& callbacks);

}  // namespace stsopt::util
