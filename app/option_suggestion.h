// "Did you mean --alpha?" for a mistyped option: CLI11 reports the unknown argument, and this
// names the command's nearest option.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace stsopt::cli {

// For the first "--name" in argv that the command it follows does not know, the message
// "solve: unknown option --alpah; did you mean --alpha?" (no suggestion when no option of that
// command is within two edits). Empty when every option is known.
std::string UnknownOptionMessage(const CLI::App& app, int argc, const char* const* argv);

// Edits (insertions, deletions, substitutions) between two words.
int EditDistance(const std::string& a, const std::string& b);

}  // namespace stsopt::cli
