// A bay plan's journal (README, "Runs that survive a kill"): every finished leg, one line each,
// appended and fsync'd the moment it finishes, so that rerunning the same `stsopt plan` after a
// crash or a kill -9 solves only the legs the journal does not hold.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "stsopt/plan.h"

namespace stsopt {

// The journal file's name in a plan's output folder.
inline constexpr const char* kLegJournalName = "journal";

// The file holds lines "SHA256 JSON\n": JSON is {"key": K, "result": the leg's outcome} and
// SHA256 the digest of JSON's bytes. K is LegKey (src/bay/leg_key.h): a hash of the leg's
// scenario and every option that can change its result. A line is trusted only when it ends in
// its newline, its digest matches and its outcome reads whole: anything else (the torn tail a
// crash may leave) is counted in damaged_lines() and ignored, so its leg is solved again. Open
// drops such lines for good (the journal is replaced atomically by its trusted lines), so the
// run that finds them reports them and later runs do not.
class LegJournal {
 public:
  LegJournal() = default;
  ~LegJournal();
  LegJournal(const LegJournal&) = delete;
  LegJournal& operator=(const LegJournal&) = delete;

  // Reads `path` (creating it, not its folder, when missing) and opens it for appending, with
  // O_APPEND. With damaged lines (a torn last line among them) the file is first rewritten
  // without them, so the next line appended is whole.
  bool Open(const std::string& path, std::string* error);
  // The recorded outcome of `key` onto `leg` (its own fields kept); false when not recorded.
  bool Find(const std::string& key, LegResult* leg) const;
  // Appends the leg in one write(2) and fsyncs it. Later lines of a key win on read.
  bool Append(const std::string& key, const LegResult& result, std::string* error);

  // Puts the journal, as it is now, into `folder` under its own name: a hard link (one file, no
  // copy), or a durable copy where the file system has none. For the staged output folder that
  // replaces the journal's own.
  bool KeepIn(const std::string& folder, std::string* error) const;

  int entries() const { return static_cast<int>(outcomes_.size()); }
  int damaged_lines() const { return damaged_lines_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::map<std::string, std::string> outcomes_;  // key -> the outcome's JSON text
  int damaged_lines_ = 0;
};

// The journals of `folders` (those that have one), one after the other, as one journal's text:
// lines are whole and self-checking, so the concatenation is a journal, a torn last line closed.
// For `plan merge`, whose folder keeps its own journal first and gains the shards'.
bool JoinedJournals(const std::vector<std::string>& folders, std::string* text,
                    std::string* error);

// Whether a finished leg belongs in the journal: what a rerun would reproduce. Not a leg stopped
// by its time limit, nor one whose worker died (the machine's doing, not the problem's), nor one
// refused as input (Solve's memory check depends on the memory free at the time), nor one IPOPT
// stopped for want of memory.
bool Journalled(const LegResult& result);

}  // namespace stsopt
