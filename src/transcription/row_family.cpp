#include "transcription/row_family.h"

namespace stsopt::transcription {

void AddStageRows(const StageSchedule& schedule, int interval, TermAssembly* rows) {
  for (const RowStep& step : schedule)
    for (double tau : step.points)
      for (RowFamily* family : step.families) family->AddRows(interval, tau, rows);
}

}  // namespace stsopt::transcription
