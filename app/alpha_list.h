// The alphas of `stsopt pareto`: "0.01:0.01:0.99" (start:step:stop) or "0.01,0.5,0.99".
#pragma once

#include <string>
#include <vector>

namespace stsopt::cli {

// Parses `text` for the option named `option`; on failure names the option and the reason.
bool ParseAlphaList(const std::string& option, const std::string& text,
                    std::vector<double>* alphas, std::string* error);

}  // namespace stsopt::cli
