#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace stsopt::cli {

ProgressBar::ProgressBar(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::Update(int done, int total, const std::string& what, double seconds_left) {
  if (quiet_ || total <= 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = seconds_left >= 0.0 ? seconds_left
                     : done > 0          ? elapsed * (total - done) / done
                                         : 0.0;
  if (!terminal_) {
    std::fprintf(stderr, "%s: %d/%d %s (elapsed %.1f s, ETA %.1f s)\n", label_.c_str(), done,
                 total, what.c_str(), elapsed, eta);
    return;
  }
  constexpr int kWidth = 30;
  const int filled = done * kWidth / total;
  std::string bar(filled, '#');
  bar.append(kWidth - filled, '.');
  // \r and clear-to-end-of-line: redraw in place.
  std::fprintf(stderr, "\r\033[K%s [%s] %d/%d  elapsed %.1f s  ETA %.1f s  %s", label_.c_str(),
               bar.c_str(), done, total, elapsed, eta, what.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::Finish() {
  if (drawn_ && terminal_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace stsopt::cli
