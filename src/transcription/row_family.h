// The rows of the transcription come in families of one kind each: the collocation defects, the
// epigraph rows, the interpolated state bounds, the drive limits. A stage (one interval) is a
// schedule of families, each asked for its rows at points of the stage, and the schedule's
// order is the NLP's row order. A phase of another kind (issue 9: a time-domain phase) brings
// its own stages, families and schedule, and adds them to the same TermAssembly.
#pragma once

#include <vector>

#include "transcription/term_assembly.h"

namespace stsopt::transcription {

class RowFamily {
 public:
  virtual ~RowFamily() = default;
  // Adds the family's rows and terms at unit coordinate tau of stage `interval`.
  virtual void AddRows(int interval, double tau, TermAssembly* rows) = 0;
};

// At each of `points` (unit coordinates of the stage), each of `families` in turn.
struct RowStep {
  std::vector<double> points;
  std::vector<RowFamily*> families;
};
using StageSchedule = std::vector<RowStep>;

void AddStageRows(const StageSchedule& schedule, int interval, TermAssembly* rows);

}  // namespace stsopt::transcription
