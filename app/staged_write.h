// The write every command that replaces its output folder makes (solve, pareto, plan): into a
// staged folder, its results first, then its figures and report, then the swap.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace stsopt::cli {

struct StagedWrite {
  // The results: when they fail, the folder is left as it was.
  std::function<bool(const std::string& staging, std::string* error)> results;
  // Figures (none when empty); *files are their paths in the staging folder.
  std::function<bool(const std::string& staging, std::vector<std::string>* files,
                     std::string* error)> figures;
  bool report = false;  // report.html, from the staged files themselves as `stsopt report` reads
};

// Writes `write` into a staged folder that then replaces `out`. A figure or the report that
// fails still leaves the results (the folder is swapped in all the same) and exits 5, as does a
// failure of the results or the swap; on success returns true and sets *files to the figures'
// paths under `out`. On failure the message is printed and *exit_code is set.
bool WriteStagedFolder(const std::string& out, const StagedWrite& write,
                       std::vector<std::string>* files, int* exit_code);

}  // namespace stsopt::cli
