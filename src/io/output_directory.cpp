// Output folders, checked before a long solve so that one that cannot be written costs none.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "stsopt/io.h"

namespace stsopt {

namespace {

std::string Quoted(const std::filesystem::path& path) { return "\"" + path.string() + "\""; }

}  // namespace

bool CheckOutputDirectory(const std::string& directory, std::string* error) {
  const std::filesystem::path folder = directory.empty() ? "." : directory;
  const auto fail = [&](const std::string& reason) {
    if (error != nullptr)
      *error = "cannot write to the output folder " + Quoted(folder) + ": " + reason;
    return false;
  };
  // The nearest part of the path that exists decides: the folder itself, or the ancestor in
  // which the rest would be created. Nothing is created here, so a failed solve leaves nothing.
  std::filesystem::path existing = folder;
  struct stat info {};
  while (stat(existing.c_str(), &info) != 0) {
    // ENOTDIR: a part of the path is a file; found (and named) further up.
    if (errno != ENOENT && errno != ENOTDIR)
      return fail(Quoted(existing) + ": " + std::strerror(errno));
    std::filesystem::path parent = existing.parent_path();
    if (parent.empty()) parent = ".";
    if (parent == existing) return fail(Quoted(existing) + ": " + std::strerror(errno));
    existing = parent;
  }
  const std::string where = existing == folder ? "" : Quoted(existing) + ": ";
  if (!S_ISDIR(info.st_mode)) return fail(where + std::strerror(ENOTDIR));
  // The effective ids, as open() and mkdir() will use them (root passes, unless read-only).
  if (faccessat(AT_FDCWD, existing.c_str(), W_OK | X_OK, AT_EACCESS) != 0)
    return fail(where + std::strerror(errno));
  return true;
}

}  // namespace stsopt
