// One run at a time per output folder: a second run writing the same --out is refused.
#pragma once

#include <string>
#include <vector>

namespace stsopt {

// A POSIX record lock (fcntl F_SETLK) on DIR.stsopt-lock beside DIR (inside DIR, as
// DIR/.stsopt-lock, when DIR's parent cannot be written, so that no run can replace DIR as a
// whole), held from Acquire() until Release() or the destructor. The kernel drops it when the
// process ends however it ends, so a killed run leaves no stale lock; and a record lock is never
// inherited over fork, so pareto's workers hold nothing once their parent is gone. The file holds
// the holder's pid and command, for the message a second run prints. Release() removes the file
// (while still holding the lock: a run that opened it meanwhile sees it gone and locks the new
// one) and the parents Acquire() created.
// Record locks belong to the process, so a second lock of the same folder in this process is
// refused by a table of the locks it holds, checked before the file is opened. Do not open the
// lock file otherwise in a process that holds it: closing any descriptor of it drops the lock.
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
