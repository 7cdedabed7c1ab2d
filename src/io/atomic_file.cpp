// Whole-or-nothing file writes: readers of an output never see a half-written file.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <random>
#include <string>

#include "stsopt/io.h"

namespace stsopt {

namespace {

bool Fail(std::string* error, const std::string& path, const std::string& reason) {
  if (error != nullptr) *error = "cannot write \"" + path + "\": " + reason;
  return false;
}

// Creates a new, unique file beside `path` (same folder, so rename cannot cross file systems).
// open(O_EXCL) rather than mkstemp, so that the file gets the usual permissions under umask.
int CreateTemporaryBeside(const std::string& path, std::string* temporary_path) {
  static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device entropy;
  std::mt19937 generator(entropy() ^ static_cast<unsigned>(getpid()));
  std::uniform_int_distribution<int> letter(0, sizeof(kAlphabet) - 2);
  constexpr int kAttempts = 100;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    std::string suffix(6, ' ');
    for (char& c : suffix) c = kAlphabet[letter(generator)];
    *temporary_path = path + ".tmp-" + suffix;
    const int fd = open(temporary_path->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

}  // namespace

bool CreateOutputDirectory(const std::string& directory, std::string* error) {
  const std::filesystem::path folder = directory.empty() ? "." : directory;
  std::error_code code;
  std::filesystem::create_directories(folder, code);
  if (!code) return true;
  if (error != nullptr)
    *error = "cannot create directory \"" + folder.string() + "\": " + code.message();
  return false;
}

bool WriteFileAtomically(const std::string& path, const std::string& contents,
                         std::string* error) {
  std::string temporary_path;
  const int fd = CreateTemporaryBeside(path, &temporary_path);
  if (fd < 0) return Fail(error, path, std::strerror(errno));

  const auto abandon = [&](int error_number) {
    unlink(temporary_path.c_str());
    return Fail(error, path, std::strerror(error_number));
  };
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t result = write(fd, contents.data() + written, contents.size() - written);
    if (result < 0) {
      if (errno == EINTR) continue;
      const int write_error = errno;
      close(fd);
      return abandon(write_error);
    }
    written += static_cast<size_t>(result);
  }
  // close() is where some file systems (NFS) finally report a failed write.
  if (close(fd) != 0) return abandon(errno);
  if (std::rename(temporary_path.c_str(), path.c_str()) != 0) return abandon(errno);
  return true;
}

}  // namespace stsopt
