// What every stsopt command shares: exit codes and error reporting.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "stsopt/verify.h"

namespace stsopt::cli {

// Exit codes, documented in --help (kExitCodesHelp) and the README.
constexpr int kExitSolved = 0;        // solved, and verified unless --no-verify
constexpr int kExitBadInput = 2;      // refused before solving; nothing written
constexpr int kExitNotConverged = 3;  // the solver failed; nothing written
constexpr int kExitNotVerified = 4;   // converged, but the time-domain replay does not bear it
                                      // out (hits a stack, or could not be run); files written
constexpr int kExitOutputFailed = 5;  // results or figures could not be written (the output
                                      // folder is checked before solving, too)
extern const char* const kExitCodesHelp;

// Processors online: the default number of worker processes.
int CoreCount();

// Prints "stsopt: message" on standard error and returns `code`.
int Fail(int code, const std::string& message);

// The report's verdict, on standard error, for a solution that is not verified: `what` names
// the solution ("the solution", "results/paper/solution.json"), then the note and the advice
// (NotVerifiedAdvice: lines that already start "stsopt: "); returns kExitNotVerified.
int NotVerified(const std::string& what, const Verification& verification,
                const std::string& note, const std::string& advice);

// `words` as lines of at most 100 columns, each starting "stsopt: " like every other message.
std::string PrefixedLines(const std::string& words);

// Prints a library's warning lines on standard error: prose wrapped, and lines that start with
// two spaces (a command, a JSON snippet) as they are.
void PrintWarning(const std::vector<std::string>& lines);

// The paths of files written into a staged folder, as they are once it replaced `out`.
std::vector<std::string> InFolder(const std::vector<std::string>& files,
                                  const std::string& staging, const std::string& out);

// "key=value" pairs of --ipopt-option into a map; names the bad pair in *error.
bool ParseIpoptOptions(const std::vector<std::string>& pairs,
                       std::map<std::string, std::string>* options, std::string* error);

}  // namespace stsopt::cli
