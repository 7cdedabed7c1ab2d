// Progress of a sweep on standard error: a bar redrawn in place on a terminal, plain lines
// otherwise (logs, CI), nothing when quiet.
#pragma once

#include <chrono>
#include <string>

namespace stsopt::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool quiet);
  // `done` of `total` finished; `what` says which (e.g. "alpha 0.45 converged, warm, 17 it").
  // `seconds_left` is the caller's estimate; without one (negative), the share of the work
  // done sets it, which suits steps of about equal cost.
  void Update(int done, int total, const std::string& what, double seconds_left = -1.0);
  // Ends the bar's line on a terminal.
  void Finish();

 private:
  std::string label_;
  bool quiet_, terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace stsopt::cli
