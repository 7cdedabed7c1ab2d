// A bay plan's journal (include/stsopt/leg_journal.h).
#include "stsopt/leg_journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bay/leg_outcome_json.h"
#include "io/temporary_names.h"
#include "stsopt/io.h"
#include "util/sha256.h"

namespace stsopt {
namespace {

constexpr size_t kDigestLength = 64;

bool Fail(std::string* error, const std::string& path, const std::string& step) {
  if (error != nullptr)
    *error = "cannot " + step + " the plan's journal \"" + path + "\": " + std::strerror(errno);
  return false;
}

// Writes all of `bytes` at the end of the file: one write(2), which O_APPEND makes a single
// append; looping only where the kernel wrote less (a full disk, a signal).
bool WriteAll(int fd, const std::string& bytes) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;  // nothing written and no reason given: not a stale errno
      return false;
    }
    written += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

bool Journalled(const LegResult& result) {
  // Not what depends on the run rather than the leg: a time limit, a dead worker, memory.
  return result.status != SolveStatus::kTimeLimit && result.status != SolveStatus::kInvalidInput &&
         result.solver_status != "Worker_Failed" && result.solver_status != "Insufficient_Memory";
}

LegJournal::~LegJournal() {
  if (fd_ >= 0) close(fd_);
}

bool LegJournal::Open(const std::string& path, std::string* error) {
  path_ = path;
  struct stat info {};
  const bool existed = stat(path.c_str(), &info) == 0;
  fd_ = open(path.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) return Fail(error, path, "open");
  if (!existed && io::SyncDirectory(io::FolderOf(path)) != 0) return Fail(error, path, "fsync");
  std::string text;
  char buffer[1 << 16];
  for (off_t offset = 0;;) {
    const ssize_t n = pread(fd_, buffer, sizeof buffer, offset);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Fail(error, path, "read");
    if (n == 0) break;
    text.append(buffer, static_cast<size_t>(n));
    offset += n;
  }
  std::string trusted_lines;  // what the journal keeps when it has damaged ones
  size_t begin = 0;
  for (size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
    const std::string line = text.substr(begin, end - begin);
    const std::string json_text = line.size() > kDigestLength + 1
                                      ? line.substr(kDigestLength + 1) : std::string();
    bool trusted = !json_text.empty() && line[kDigestLength] == ' ' &&
                   line.compare(0, kDigestLength, util::Sha256Hex(json_text)) == 0;
    if (trusted) {
      try {
        const util::Json json = util::Json::parse(json_text);
        const std::string key = json.at("key").get<std::string>();
        bay::LegOutcomeFromJson(LegResult{}, json.at("result"));  // reads whole, or not at all
        outcomes_[key] = json.at("result").dump();
      } catch (const std::exception&) {
        trusted = false;
      }
    }
    if (trusted) {
      trusted_lines += line + "\n";
    } else {
      ++damaged_lines_;
    }
  }
  if (begin < text.size()) ++damaged_lines_;  // a torn last line
  if (damaged_lines_ == 0) return true;
  // Dropped, not kept: the journal is replaced (atomically) by its trusted lines, so that only
  // this run reports the damage, and the next line appended is whole.
  if (!WriteFileAtomically(path, trusted_lines, error)) return false;
  close(fd_);
  fd_ = open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) return Fail(error, path, "open");
  return true;
}

bool LegJournal::Find(const std::string& key, LegResult* leg) const {
  const auto found = outcomes_.find(key);
  if (found == outcomes_.end()) return false;
  *leg = bay::LegOutcomeFromJson(*leg, util::Json::parse(found->second));
  return true;
}

bool LegJournal::Append(const std::string& key, const LegResult& result, std::string* error) {
  const util::Json outcome = bay::LegOutcomeToJson(result);
  const std::string json_text = util::Json{{"key", key}, {"result", outcome}}.dump();
  if (!WriteAll(fd_, util::Sha256Hex(json_text) + " " + json_text + "\n"))
    return Fail(error, path_, "append to");
  if (fdatasync(fd_) != 0) return Fail(error, path_, "fsync");
  outcomes_[key] = outcome.dump();
  return true;
}

bool LegJournal::KeepIn(const std::string& folder, std::string* error) const {
  const std::string kept = (std::filesystem::path(folder) / kLegJournalName).string();
  if (link(path_.c_str(), kept.c_str()) == 0) return io::SyncDirectory(folder) == 0 ||
                                                     Fail(error, kept, "fsync");
  std::ifstream in(path_, std::ios::binary);
  std::ostringstream read;
  read << in.rdbuf();
  if (!in.is_open() || in.bad()) {
    errno = EIO;  // a stream gives no reason of its own
    return Fail(error, path_, "read");
  }
  return WriteFileAtomically(kept, read.str(), error);
}

bool JoinedJournals(const std::vector<std::string>& folders, std::string* text,
                    std::string* error) {
  text->clear();
  for (const std::string& folder : folders) {
    const std::string path = (std::filesystem::path(folder) / kLegJournalName).string();
    std::error_code missing;
    if (!std::filesystem::exists(path, missing)) continue;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream read;
    read << in.rdbuf();
    if (!in.is_open() || in.bad()) {
      errno = EIO;
      return Fail(error, path, "read");
    }
    *text += read.str();
    if (!text->empty() && text->back() != '\n') *text += '\n';  // a torn line, closed
  }
  return true;
}

}  // namespace stsopt
