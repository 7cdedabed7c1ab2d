// Lists given on the command line: alphas ("0.01:0.01:0.99" as start:step:stop, or
// "0.01,0.5,0.99"), integers ("25,50,100") and names ("uniform,graded").
#pragma once

#include <string>
#include <vector>

namespace stsopt::cli {

// Parses `text` for the option named `option`; on failure names the option and the reason.
bool ParseAlphaList(const std::string& option, const std::string& text,
                    std::vector<double>* alphas, std::string* error);
bool ParseIntegerList(const std::string& option, const std::string& text,
                      std::vector<int>* values, std::string* error);
// Non-empty comma-separated words.
bool ParseNameList(const std::string& option, const std::string& text,
                   std::vector<std::string>* names, std::string* error);

}  // namespace stsopt::cli
