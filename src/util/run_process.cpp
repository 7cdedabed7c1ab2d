#include "util/run_process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace stsopt::util {

ProcessResult RunProcess(const std::vector<std::string>& argv,
                         const std::string& working_directory) {
  ProcessResult result;
  if (argv.empty()) {
    result.error_output = "no program given";
    return result;
  }
  int fds[2];
  if (pipe(fds) != 0) {
    result.error_output = std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    result.error_output = std::string("fork: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return result;
  }
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    const int null_fd = open("/dev/null", O_RDWR);
    if (null_fd >= 0) {
      dup2(null_fd, STDIN_FILENO);
      dup2(null_fd, STDOUT_FILENO);
    }
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    if (!working_directory.empty() && chdir(working_directory.c_str()) != 0) _exit(126);
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  char chunk[4096];
  for (;;) {
    const ssize_t got = read(fds[0], chunk, sizeof(chunk));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    result.error_output.append(chunk, static_cast<size_t>(got));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
    if (result.exit_code == 127) {
      result.error_output += "'" + argv[0] + "' was not found (is it installed?)";
      return result;
    }
    if (result.exit_code == 126) {
      result.error_output += "cannot enter \"" + working_directory + "\"";
      return result;
    }
  }
  result.started = true;
  return result;
}

}  // namespace stsopt::util
