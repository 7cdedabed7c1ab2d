#include "cli_common.h"

#include <cstdio>

namespace stsopt::cli {

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "stsopt: %s\n", message.c_str());
  return code;
}

bool ParseIpoptOptions(const std::vector<std::string>& pairs,
                       std::map<std::string, std::string>* options, std::string* error) {
  for (const std::string& pair : pairs) {
    const size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == pair.size()) {
      *error = "--ipopt-option: expected key=value, got '" + pair + "'";
      return false;
    }
    (*options)[pair.substr(0, eq)] = pair.substr(eq + 1);
  }
  return true;
}

}  // namespace stsopt::cli
