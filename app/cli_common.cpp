#include "cli_common.h"

#include <unistd.h>

#include <cstdio>

namespace stsopt::cli {

const char* const kExitCodesHelp =
    "Exit codes: 0 solved (and verified, unless --no-verify), 2 bad input (nothing written),\n"
    "3 the solver did not converge (nothing written), 4 converged but NOT verified: the\n"
    "plan is under-resolved (an interval longer than a sway period), or the drive-level replay\n"
    "(speed-controlled drives following the plan) hits a stack, breaks the rope or depth\n"
    "limits, misses the planned objective by more than 5 %, or could not be run (the files are\n"
    "written, with \"verified\": false and the reason), 5 results or figures could not be\n"
    "written (the output folder is checked before solving; the message names the path and the\n"
    "reason), or another stsopt run is writing the same output folder (its pid is named).\n"
    "pareto: 3 when some alpha did not converge (the others are written). plan: 3 when some\n"
    "leg did not converge, 4 when some converged leg is not verified (the plan is written).";

int CoreCount() {
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  return cores > 0 ? static_cast<int>(cores) : 1;
}

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "stsopt: %s\n", message.c_str());
  return code;
}

int NotVerified(const std::string& what, const Verification& verification,
                const std::string& note, const std::string& advice) {
  std::fprintf(stderr, "stsopt: %s is NOT verified: %s\n", what.c_str(),
               verification.reason.c_str());
  if (!note.empty()) std::fprintf(stderr, "stsopt: %s\n", note.c_str());
  std::fprintf(stderr, "%s", advice.c_str());
  return kExitNotVerified;
}

std::string PrefixedLines(const std::string& words) {
  constexpr size_t kWidth = 100 - 8;  // "stsopt: "
  std::string text;
  size_t begin = 0;
  while (words.size() - begin > kWidth) {
    size_t end = words.rfind(' ', begin + kWidth);
    if (end == std::string::npos || end <= begin) end = words.find(' ', begin + kWidth);
    if (end == std::string::npos) break;
    text += "stsopt: " + words.substr(begin, end - begin) + "\n";
    begin = end + 1;
  }
  return text + "stsopt: " + words.substr(begin) + "\n";
}

void PrintWarning(const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    const bool verbatim = line.rfind("  ", 0) == 0;
    std::fprintf(stderr, "%s",
                 verbatim ? ("stsopt: " + line + "\n").c_str() : PrefixedLines(line).c_str());
  }
}

std::vector<std::string> InFolder(const std::vector<std::string>& files,
                                  const std::string& staging, const std::string& out) {
  std::vector<std::string> moved;
  for (const std::string& file : files) {
    const bool inside = file.rfind(staging, 0) == 0;
    moved.push_back(inside ? out + file.substr(staging.size()) : file);
  }
  return moved;
}

bool ParseIpoptOptions(const std::vector<std::string>& pairs,
                       std::map<std::string, std::string>* options, std::string* error) {
  for (const std::string& pair : pairs) {
    const size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == pair.size()) {
      *error = "--ipopt-option: expected key=value, got '" + pair + "'";
      return false;
    }
    (*options)[pair.substr(0, eq)] = pair.substr(eq + 1);
  }
  return true;
}

}  // namespace stsopt::cli
