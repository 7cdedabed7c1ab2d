// What every stsopt command shares: exit codes and error reporting.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace stsopt::cli {

// Exit codes, documented in --help.
constexpr int kExitSolved = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNotConverged = 3;
constexpr int kExitOutputFailed = 5;  // results or figures could not be written

// Prints "stsopt: message" on standard error and returns `code`.
int Fail(int code, const std::string& message);

// "key=value" pairs of --ipopt-option into a map; names the bad pair in *error.
bool ParseIpoptOptions(const std::vector<std::string>& pairs,
                       std::map<std::string, std::string>* options, std::string* error);

}  // namespace stsopt::cli
