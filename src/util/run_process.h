// Running an external program (gnuplot) and collecting what it says on standard error.
#pragma once

#include <string>
#include <vector>

namespace stsopt::util {

struct ProcessResult {
  bool started = false;   // false: could not fork or the program was not found
  int exit_code = -1;     // -1 when killed by a signal
  std::string error_output;  // its standard error (and the reason when not started)
};

// Runs argv[0] (looked up in PATH) with `argv`, in `working_directory`, standard input from
// /dev/null and standard output discarded, and waits for it.
ProcessResult RunProcess(const std::vector<std::string>& argv,
                         const std::string& working_directory);

}  // namespace stsopt::util
