#include "figure_arguments.h"

#include <cstdio>

#include "list_arguments.h"

namespace stsopt::cli {

void FigureArguments::AddTo(CLI::App* command, const std::string& without) {
  command->add_option("--format", formats, "Figure formats: png, svg or png,svg (default)");
  command->add_flag("--no-figures", no_figures, without + ", no gnuplot");
}

bool FigureArguments::ApplyTo(FigureOptions* options, std::string* error) const {
  if (no_figures) return true;
  if (ParseNameList("--format", formats, &options->formats, error) && options->IsValid(error))
    return true;
  // The library names its field (FigureOptions::formats); the user typed --format.
  const std::string field = "formats:";
  if (error->rfind(field, 0) == 0) *error = "--format:" + error->substr(field.size());
  if (error->rfind("--", 0) != 0) *error = "--" + *error;
  return false;
}

void PrintFigureFiles(const std::vector<std::string>& files) {
  if (files.empty()) return;
  std::printf("figures:");
  for (const std::string& file : files) std::printf(" %s", file.c_str());
  std::printf("\n");
}

}  // namespace stsopt::cli
