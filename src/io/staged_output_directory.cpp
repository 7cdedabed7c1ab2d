// Output folders replaced as a whole: a rerun leaves only its own files, and an interrupted one
// leaves the old folder as it was.
#include <fcntl.h>
#include <stdio.h>  // renameat2
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "io/temporary_names.h"
#include "stsopt/figures.h"
#include "stsopt/io.h"
#include "stsopt/report.h"

namespace stsopt {

namespace fs = std::filesystem;

namespace {

std::string Quoted(const fs::path& path) { return "\"" + path.string() + "\""; }

bool EndsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// What solve, pareto, convergence and plan write at the top of their folders (and the temporary
// names of their writes): a folder holding anything else is not stsopt's to replace.
bool WrittenByStsopt(const fs::directory_entry& entry) {
  static const char* const kFiles[] = {"solution.json", "trajectory.csv", "pareto.csv",
                                       "pareto.json",   "tradeoff.md",    "convergence.csv",
                                       "convergence.md", "plan.csv",       "plan.json",
                                       "summary.md",    "shard.json",     "journal",
                                       kHtmlReportFile};
  // The figures' own lists, so that a figure added there is one this folder may replace.
  static const std::vector<std::string> kFigures = [] {
    std::vector<std::string> names = ParetoFigureNames();  // the front's and the solutions'
    names.push_back("convergence");
    for (const std::string& name : PlanFigureNames()) names.push_back(name);
    return names;
  }();
  const std::string name = entry.path().filename().string();
  std::error_code code;
  if (entry.is_directory(code))
    return name.rfind("alpha-", 0) == 0 || name == "gnuplot" || name == "convergence";
  if (name.find(".tmp-") != std::string::npos) return true;
  if (EndsWith(name, "stsopt-lock")) return true;  // OutputDirectoryLock's, of a folder in it
  if (name[0] == '.' && EndsWith(name, ".partial")) return true;  // a figure being drawn
  for (const char* file : kFiles)
    if (name == file) return true;
  for (const std::string& figure : kFigures)
    if (name == figure + ".png" || name == figure + ".svg") return true;
  return false;
}

// `inner` is `outer` or lies inside it (both absolute and normal).
bool IsWithin(const fs::path& inner, const fs::path& outer) {
  const auto [mismatch, unused] = std::mismatch(outer.begin(), outer.end(), inner.begin(),
                                                inner.end());
  return mismatch == outer.end();
}

}  // namespace

fs::path io::ResolvedFolder(const std::string& directory) {
  std::error_code code;
  const fs::path folder = fs::absolute(directory.empty() ? "." : directory, code);
  const fs::path resolved = fs::weakly_canonical(folder, code);
  return code ? folder.lexically_normal() : resolved;
}

bool CheckReplaceableOutputDirectory(const std::string& directory, std::string* error) {
  if (!CheckOutputDirectory(directory, error)) return false;
  const fs::path folder = io::ResolvedFolder(directory);
  const auto fail = [&](const std::string& reason) {
    if (error != nullptr)
      *error = "cannot write to the output folder " + Quoted(directory.empty() ? "." : directory) +
               ": " + reason;
    return false;
  };
  std::error_code code;
  if (!fs::exists(folder, code)) return true;  // CheckOutputDirectory checked where it will be
  if (IsWithin(io::ResolvedFolder("."), folder))
    return fail("it holds the working folder, which stsopt does not replace; give --out a "
                "folder of its own");
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, code)) {
    if (!WrittenByStsopt(entry)) {
      return fail("it holds " + Quoted(entry.path().filename()) +
                  ", which stsopt did not write, and stsopt replaces its output folder as a "
                  "whole; give --out a new or empty folder, or move that out of it");
    }
  }
  if (code) return fail(code.message());
  // The new contents are made beside the folder and renamed into its place.
  const fs::path parent = folder.parent_path();
  if (faccessat(AT_FDCWD, parent.c_str(), W_OK | X_OK, AT_EACCESS) != 0)
    return fail(Quoted(parent) + ", where its replacement is made: " + std::strerror(errno));
  return true;
}

StagedOutputDirectory::StagedOutputDirectory(const std::string& directory)
    : directory_(io::ResolvedFolder(directory).string()), shown_(directory) {}

StagedOutputDirectory::~StagedOutputDirectory() {
  if (staging_.empty() || committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

bool StagedOutputDirectory::Begin(std::string* error) {
  const fs::path folder = directory_;
  if (!CreateOutputDirectory(folder.parent_path().string(), error)) return false;
  constexpr int kAttempts = 100;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::string candidate = directory_ + ".tmp-" + io::TemporarySuffix();
    if (mkdir(candidate.c_str(), 0777) == 0) {
      staging_ = candidate;
      return true;
    }
    if (errno != EEXIST) {
      if (error != nullptr)
        *error = "cannot create the new output folder \"" + candidate + "\": " +
                 std::strerror(errno);
      return false;
    }
  }
  if (error != nullptr) *error = "cannot create the new output folder beside \"" + shown_ + "\"";
  return false;
}

bool StagedOutputDirectory::Commit(std::string* error) {
  const auto fail = [&](const std::string& step) {
    if (error != nullptr)
      *error = "cannot replace the output folder \"" + shown_ + "\" with \"" + staging_ +
               "\": " + step + ": " + std::strerror(errno);
    return false;
  };
  // The staged entries are durable before they become the folder's.
  if (io::SyncDirectory(staging_) != 0) return fail("fsync");
  struct stat info {};
  if (stat(directory_.c_str(), &info) != 0) {
    if (errno != ENOENT) return fail("stat");
    if (std::rename(staging_.c_str(), directory_.c_str()) != 0) return fail("rename");
  } else if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, directory_.c_str(),
                       RENAME_EXCHANGE) != 0) {
    // No atomic exchange on this file system: two renames, between which the folder is
    // missing and its old contents are whole under the staging name's sibling.
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return fail("rename");
    const std::string old = directory_ + ".old-" + io::TemporarySuffix();
    if (std::rename(directory_.c_str(), old.c_str()) != 0) return fail("rename");
    if (std::rename(staging_.c_str(), directory_.c_str()) != 0) {
      const int rename_error = errno;
      std::rename(old.c_str(), directory_.c_str());  // put the old folder back
      errno = rename_error;
      return fail("rename");
    }
    staging_ = old;
  }
  committed_ = true;
  if (io::SyncDirectory(io::FolderOf(directory_)) != 0) return fail("fsync of its parent");
  // The old contents, now under the staging name; a crash here only leaves them behind.
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  return true;
}

}  // namespace stsopt
