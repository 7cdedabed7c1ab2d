// One run at a time per output folder: a second run writing the same --out is refused.
#pragma once

#include <string>
#include <vector>

namespace stsopt {

// An flock(2) on DIR.stsopt-lock beside DIR (inside DIR, as DIR/.stsopt-lock, when DIR's parent
// cannot be written, so that no run can replace DIR as a whole), held from Acquire() until
// Release() or the destructor. The kernel drops it when the process ends however it ends, so a
// killed run leaves no stale lock; the file holds the holder's pid and command, for the message
// a second run prints. Release() removes the file (while still holding the lock: a run that
// opened it meanwhile sees it gone and locks the new one) and the parents Acquire() created.
// Forked children (pareto's workers) close their copy at once: they never hold the lock of a
// parent that was killed, and closing a copy does not release the parent's flock.
class OutputDirectoryLock {
 public:
  explicit OutputDirectoryLock(const std::string& directory);
  ~OutputDirectoryLock();
  OutputDirectoryLock(const OutputDirectoryLock&) = delete;
  OutputDirectoryLock& operator=(const OutputDirectoryLock&) = delete;

  // Takes the lock, creating DIR's parents as needed. Fails when another run holds it, naming
  // the folder, that run's pid and command, and the lock file; or when the lock file cannot be
  // made, naming it and the OS reason. `holder` says who this run is ("stsopt solve").
  bool Acquire(const std::string& holder, std::string* error);
  void Release();
  // Where the lock is (or would be) taken; absolute, links resolved.
  const std::string& lock_path() const { return lock_path_; }

 private:
  bool CreateParents(std::string* error);

  std::string shown_;      // the folder as the user gave it, for messages
  std::string lock_path_;
  std::vector<std::string> created_;  // parents Acquire() made, outermost first
  int fd_ = -1;
};

}  // namespace stsopt
