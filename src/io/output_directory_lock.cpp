// The lock that keeps two runs from writing one output folder at the same time.
#include "stsopt/output_directory_lock.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "io/temporary_names.h"

namespace stsopt {

namespace fs = std::filesystem;

namespace {

std::string Quoted(const std::string& path) { return "\"" + path + "\""; }

// The locks this process holds. A POSIX record lock belongs to the process, so a second
// F_SETLK on the same file from this process would succeed: this table refuses it instead, and
// it is consulted before the file is opened, since closing any descriptor of a locked file
// drops this process's lock on it. Entries carry the pid that made them: a forked child (which
// holds no record locks) ignores its parent's.
struct HeldLock {
  std::string path;
  dev_t device;
  ino_t inode;
  pid_t owner;
  std::string holder;  // as written into the file
};
std::mutex held_mutex;
std::vector<HeldLock>& HeldLocks() {
  static std::vector<HeldLock> held;
  return held;
}

// The holder text of this process's lock on `path`, if it holds one; call with held_mutex.
const HeldLock* HeldByThisProcess(const std::string& path) {
  struct stat named {};
  const bool exists = stat(path.c_str(), &named) == 0;
  for (const HeldLock& lock : HeldLocks()) {
    if (lock.owner != getpid()) continue;
    if (lock.path == path ||
        (exists && lock.device == named.st_dev && lock.inode == named.st_ino))
      return &lock;
  }
  return nullptr;
}

void ForgetHeld(const std::string& path) {
  std::vector<HeldLock>& held = HeldLocks();
  for (auto it = held.begin(); it != held.end(); ++it) {
    if (it->path == path && it->owner == getpid()) {
      held.erase(it);
      return;
    }
  }
}

// A write lock on the whole file, not waiting; errno as fcntl left it on failure.
bool LockWholeFile(int fd) {
  struct flock whole {};
  whole.l_type = F_WRLCK;
  whole.l_whence = SEEK_SET;
  whole.l_start = 0;
  whole.l_len = 0;
  return fcntl(fd, F_SETLK, &whole) == 0;
}

// Beside the folder, unless its parent cannot take a file: then no run can replace the folder
// whole (solve and pareto refuse it), and its writers lock inside it.
std::string LockPathFor(const fs::path& folder) {
  const fs::path parent = folder.parent_path();
  const bool inside = !folder.has_filename() ||
                      (faccessat(AT_FDCWD, parent.c_str(), F_OK, 0) == 0 &&
                       faccessat(AT_FDCWD, parent.c_str(), W_OK | X_OK, AT_EACCESS) != 0 &&
                       fs::is_directory(folder));
  if (inside) return (folder / ".stsopt-lock").string();
  return folder.string() + ".stsopt-lock";
}

// What the holder wrote into the lock file: "pid 1234, stsopt pareto".
std::string HolderOf(int fd) {
  char text[256] = {};
  const ssize_t got = pread(fd, text, sizeof(text) - 1, 0);
  std::string holder = got > 0 ? std::string(text, static_cast<size_t>(got)) : "";
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
  return holder.empty() ? "pid not yet recorded" : holder;
}

}  // namespace

OutputDirectoryLock::OutputDirectoryLock(const std::string& directory)
    : shown_(directory.empty() ? "." : directory),
      lock_path_(LockPathFor(io::ResolvedFolder(directory))) {}

OutputDirectoryLock::~OutputDirectoryLock() { Release(); }

bool OutputDirectoryLock::CreateParents(std::string* error) {
  std::vector<fs::path> missing;
  for (fs::path parent = fs::path(lock_path_).parent_path();
       !parent.empty() && access(parent.c_str(), F_OK) != 0; parent = parent.parent_path()) {
    missing.push_back(parent);
    if (parent == parent.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (mkdir(it->c_str(), 0777) == 0) {
      created_.push_back(it->string());
    } else if (errno != EEXIST) {
      if (error != nullptr)
        *error = "cannot write to the output folder " + Quoted(shown_) + ": cannot create " +
                 Quoted(it->string()) + ": " + std::strerror(errno);
      return false;
    }
  }
  return true;
}

bool OutputDirectoryLock::Acquire(const std::string& holder, std::string* error) {
  if (fd_ >= 0) return true;
  const std::lock_guard<std::mutex> guard(held_mutex);
  const auto fail = [&](const std::string& reason) {
    if (error != nullptr) *error = reason;
    Release();  // the parents made for the lock file
    return false;
  };
  // A few rounds: the file may be removed by the run that held it, between our open and flock.
  constexpr int kAttempts = 20;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    if (!CreateParents(error)) return fail(error != nullptr ? *error : "");
    if (const HeldLock* mine = HeldByThisProcess(lock_path_))
      return fail("another stsopt run (" + mine->holder + ") is writing the output folder " +
                  Quoted(shown_) + " (it holds " + Quoted(lock_path_) +
                  "); wait for it to end, or write to another folder");
    const int fd = open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
      if (errno == ENOENT) continue;  // a parent was removed by a run that ended
      return fail("cannot write to the output folder " + Quoted(shown_) +
                  ": cannot create its lock file " + Quoted(lock_path_) + ": " +
                  std::strerror(errno));
    }
    if (!LockWholeFile(fd)) {
      const int lock_error = errno;
      const std::string other = HolderOf(fd);
      close(fd);
      if (lock_error == EACCES || lock_error == EAGAIN)
        return fail("another stsopt run (" + other + ") is writing the output folder " +
                    Quoted(shown_) + " (it holds " + Quoted(lock_path_) +
                    "); wait for it to end, or write to another folder");
      return fail("cannot lock the output folder " + Quoted(shown_) + " with " +
                  Quoted(lock_path_) + ": " + std::strerror(lock_error));
    }
    struct stat locked {}, named {};
    if (fstat(fd, &locked) != 0 || stat(lock_path_.c_str(), &named) != 0 ||
        locked.st_ino != named.st_ino || locked.st_dev != named.st_dev) {
      close(fd);  // removed or replaced as its holder ended: lock the file there now
      continue;
    }
    const std::string recorded = "pid " + std::to_string(getpid()) + ", " + holder;
    const std::string text = recorded + "\n";
    if (ftruncate(fd, 0) != 0 || pwrite(fd, text.data(), text.size(), 0) < 0) {
      // Only the message of a second run would lack the pid; the lock itself holds.
    }
    fd_ = fd;
    HeldLocks().push_back({lock_path_, locked.st_dev, locked.st_ino, getpid(), recorded});
    return true;
  }
  return fail("cannot lock the output folder " + Quoted(shown_) + ": its lock file " +
              Quoted(lock_path_) + " kept being replaced");
}

void OutputDirectoryLock::Release() {
  if (fd_ >= 0) {
    const std::lock_guard<std::mutex> guard(held_mutex);
    unlink(lock_path_.c_str());  // before the close: see the class comment
    ForgetHeld(lock_path_);
    close(fd_);
    fd_ = -1;
  }
  // Only the parents that stayed empty: a successful run has written its folder into them.
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) rmdir(it->c_str());
  created_.clear();
}

}  // namespace stsopt
