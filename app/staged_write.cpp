#include "staged_write.h"

#include "cli_common.h"
#include "stsopt/io.h"
#include "stsopt/report.h"

namespace stsopt::cli {

bool WriteStagedFolder(const std::string& out, const StagedWrite& write,
                       std::vector<std::string>* files, int* exit_code) {
  const auto failed = [exit_code](const std::string& error) {
    *exit_code = Fail(kExitOutputFailed, error);
    return false;
  };
  std::string error;
  StagedOutputDirectory staged(out);
  if (!staged.Begin(&error) || !write.results(staged.staging(), &error)) return failed(error);
  const std::string& staging = staged.staging();
  files->clear();
  std::string figure_error;
  const bool drawn_all = !write.figures || write.figures(staging, files, &figure_error);
  std::string report_error;
  const bool reported =
      !write.report || WriteHtmlReport(staging, staging + "/" + kHtmlReportFile, &report_error);
  if (!staged.Commit(&error)) return failed(error);
  if (!drawn_all) return failed(figure_error);
  if (!reported) return failed(report_error);
  *files = InFolder(*files, staging, out);
  return true;
}

}  // namespace stsopt::cli
