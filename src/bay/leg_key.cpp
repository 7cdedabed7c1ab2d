// The journal's key of a leg (src/bay/leg_key.h).
#include "bay/leg_key.h"

#include "source_digest.h"  // generated: cmake/source_digest.cmake
#include "stsopt/io.h"
#include "util/sha256.h"
#include "util/worker_processes.h"

#ifndef STSOPT_VERSION
#error "STSOPT_VERSION: the project's version, set by CMakeLists.txt"
#endif

namespace stsopt::bay {

std::string LegKey(const Scenario& scenario, const PlanOptions& options) {
  const SolveOptions& solve = options.solve;
  const util::Json key{
      {"journal_format", kLegJournalFormat},
      {"stsopt", STSOPT_VERSION},
      {"sources", STSOPT_SOURCE_DIGEST},
      {"scenario", util::Json::parse(ScenarioToJson(scenario, -1))},
      {"solve", {{"backend", ToString(solve.backend)},
                 {"max_iterations", solve.max_iterations},
                 {"tolerance", solve.tolerance},
                 {"complementarity_tolerance", solve.complementarity_tolerance},
                 {"ipopt_options", solve.ipopt_options}}},
      {"verify", options.verify}};
  return util::Sha256Hex(key.dump());
}

}  // namespace stsopt::bay
