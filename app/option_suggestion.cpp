#include "option_suggestion.h"

#include <algorithm>
#include <vector>

namespace stsopt::cli {

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string UnknownOptionMessage(const CLI::App& app, int argc, const char* const* argv) {
  const CLI::App* command = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (command == &app && word.rfind("-", 0) != 0) {
      // The first plain word names the command; options before it are the program's own.
      for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        if (sub->get_name() == word) command = sub;
      continue;
    }
    if (word.rfind("--", 0) != 0 || word == "--") continue;
    const std::string name = word.substr(2, word.find('=') - 2);
    std::vector<std::string> known;
    for (const CLI::Option* option : command->get_options())
      for (const std::string& long_name : option->get_lnames()) known.push_back(long_name);
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    std::string best;
    int best_distance = 3;  // at most two edits away
    for (const std::string& candidate : known) {
      const int distance = EditDistance(name, candidate);
      if (distance < best_distance) {
        best_distance = distance;
        best = candidate;
      }
    }
    const std::string where = command == &app ? "" : command->get_name() + ": ";
    return where + "unknown option --" + name +
           (best.empty() ? "" : "; did you mean --" + best + "?");
  }
  return "";
}

}  // namespace stsopt::cli
