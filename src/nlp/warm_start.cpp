#include "nlp/warm_start.h"

#include <vector>

#include "util/format.h"

namespace stsopt::nlp {

bool HasMultipliers(const NlpIterate& iterate) {
  return !iterate.bound_multipliers_lower.empty() || !iterate.bound_multipliers_upper.empty() ||
         !iterate.constraint_multipliers.empty();
}

bool CheckWarmStartMultipliers(const NlpIterate& warm_start, size_t n, size_t m,
                               std::string* error) {
  if (!HasMultipliers(warm_start)) return true;
  const struct {
    const std::vector<double>& values;
    const char* name;
    size_t size;
    const char* what;
  } arrays[] = {{warm_start.bound_multipliers_lower, "bound_multipliers_lower", n, "variables"},
                {warm_start.bound_multipliers_upper, "bound_multipliers_upper", n, "variables"},
                {warm_start.constraint_multipliers, "constraint_multipliers", m, "constraints"}};
  for (const auto& array : arrays) {
    if (array.values.size() == array.size) continue;
    *error = util::Format("warm start: %s holds %zu numbers, the problem has %zu %s; give all "
                          "three multiplier arrays, or none to start from the primal point alone",
                          array.name, array.values.size(), array.size, array.what);
    return false;
  }
  return true;
}

}  // namespace stsopt::nlp
