#include "util/worker_processes.h"

#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

namespace stsopt::util {
namespace {

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  int task = 0;
  std::string buffer;  // bytes read but not yet a whole line
  std::string failure;
};

bool WriteAll(int fd, const std::string& text) {
  const char* data = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t written = write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    left -= static_cast<size_t>(written);
  }
  return true;
}

// The worker's side: run the task, one JSON document per line, then leave without running
// the parent's atexit handlers or flushing its inherited stdio buffers.
[[noreturn]] void RunWorker(int task, int fd, const WorkerCallbacks& callbacks) {
  int code = 0;
  try {
    callbacks.run(task, [fd](const Json& message) {
      if (!WriteAll(fd, message.dump() + "\n")) _exit(3);
    });
  } catch (const std::exception& e) {
    WriteAll(fd, Json{{"worker_error", e.what()}}.dump() + "\n");
    code = 1;
  } catch (...) {
    WriteAll(fd, Json{{"worker_error", "unknown exception"}}.dump() + "\n");
    code = 1;
  }
  close(fd);
  _exit(code);
}

bool Start(int task, const WorkerCallbacks& callbacks, Worker* worker, std::string* error) {
  int fds[2];
  if (pipe(fds) != 0) {
    *error = std::string("pipe: ") + std::strerror(errno);
    return false;
  }
  std::fflush(nullptr);  // or the child would flush the parent's pending output again
  const pid_t pid = fork();
  if (pid < 0) {
    *error = std::string("fork: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return false;
  }
  if (pid == 0) {
    close(fds[0]);
    RunWorker(task, fds[1], callbacks);
  }
  close(fds[1]);
  worker->pid = pid;
  worker->fd = fds[0];
  worker->task = task;
  return true;
}

// Hands every complete line to on_message; a line that is not JSON ends the worker's trust.
// Only the parse is guarded: an exception from on_message is the caller's own and propagates.
void DeliverLines(Worker* worker, const WorkerCallbacks& callbacks) {
  size_t begin = 0;
  for (size_t end; (end = worker->buffer.find('\n', begin)) != std::string::npos; begin = end + 1) {
    if (!worker->failure.empty()) continue;
    Json message;
    try {
      message = Json::parse(worker->buffer.substr(begin, end - begin));
      if (message.contains("worker_error")) {
        worker->failure = "worker process threw: " + message["worker_error"].get<std::string>();
        continue;
      }
    } catch (const std::exception& e) {
      worker->failure = std::string("unreadable message from the worker process: ") + e.what();
      continue;
    }
    callbacks.on_message(worker->task, message);
  }
  worker->buffer.erase(0, begin);
}

std::string ExitDescription(int status) {
  if (WIFSIGNALED(status))
    return "worker process was killed by signal " + std::to_string(WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "worker process exited with code " + std::to_string(WEXITSTATUS(status));
  return "";
}

// Closes the pipe and reaps the worker before on_failure runs, which may throw.
void Finish(Worker* worker, const WorkerCallbacks& callbacks) {
  close(worker->fd);
  worker->fd = -1;
  int status = 0;
  while (waitpid(worker->pid, &status, 0) < 0 && errno == EINTR) {
  }
  worker->pid = -1;
  std::string failure = worker->failure;
  if (failure.empty()) failure = ExitDescription(status);
  if (failure.empty() && !worker->buffer.empty())
    failure = "worker process ended in the middle of a message";
  if (!failure.empty()) callbacks.on_failure(worker->task, failure);
}

// Owns the running workers: when RunInWorkerProcesses leaves by an exception (from a callback,
// or bad_alloc), every worker still running is killed and reaped, none is left behind.
class RunningWorkers {
 public:
  RunningWorkers() = default;
  RunningWorkers(const RunningWorkers&) = delete;
  RunningWorkers& operator=(const RunningWorkers&) = delete;
  ~RunningWorkers() {
    for (Worker& worker : workers) {
      if (worker.fd >= 0) close(worker.fd);
      if (worker.pid <= 0) continue;
      kill(worker.pid, SIGKILL);
      while (waitpid(worker.pid, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
  }
  std::vector<Worker> workers;
};

}  // namespace

void RunInWorkerProcesses(int task_count, int jobs, const WorkerCallbacks& callbacks) {
  RunningWorkers guard;
  std::vector<Worker>& running = guard.workers;
  // Room for every worker up front: a push_back that threw would lose a started child.
  running.reserve(static_cast<size_t>(std::max(0, std::min(jobs, task_count))));
  int next_task = 0;
  while (next_task < task_count || !running.empty()) {
    while (next_task < task_count && static_cast<int>(running.size()) < jobs) {
      Worker worker;
      std::string error;
      const int task = next_task++;
      if (Start(task, callbacks, &worker, &error)) running.push_back(std::move(worker));
      else callbacks.on_failure(task, "could not start a worker process: " + error);
    }
    if (running.empty()) continue;

    std::vector<pollfd> fds(running.size());
    for (size_t i = 0; i < running.size(); ++i) fds[i] = {running[i].fd, POLLIN, 0};
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      std::perror("stsopt: poll");
      std::abort();
    }
    for (size_t i = running.size(); i-- > 0;) {
      if (fds[i].revents == 0) continue;
      char chunk[65536];
      const ssize_t got = read(running[i].fd, chunk, sizeof(chunk));
      if (got < 0 && errno == EINTR) continue;
      if (got > 0) {
        running[i].buffer.append(chunk, static_cast<size_t>(got));
        DeliverLines(&running[i], callbacks);
        continue;
      }
      // End of file (or a read error): the worker is done. Erased first, so that an exception
      // from on_failure cannot leave an entry the guard would try to reap again.
      Worker done = std::move(running[i]);
      running.erase(running.begin() + static_cast<long>(i));
      Finish(&done, callbacks);
    }
  }
}

}  // namespace stsopt::util
