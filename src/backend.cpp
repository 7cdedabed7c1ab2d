#include <string>

#include "stsopt/solve.h"
#include "util/enum_names.h"

namespace stsopt {

const char* ToString(Backend backend) {
  switch (backend) {
    case Backend::kIpoptMumps: return "ipopt-mumps";
    case Backend::kIpoptLdl: return "ipopt-ldl";
    case Backend::kIpoptStage: return "ipopt-stage";
    case Backend::kStageIpm: return "stage-ipm";
  }
  return "ipopt-mumps";
}

const std::vector<Backend>& AllBackends() {
  static const std::vector<Backend> backends{Backend::kIpoptMumps, Backend::kIpoptLdl,
                                             Backend::kIpoptStage, Backend::kStageIpm};
  return backends;
}

const char* OptimizerName(Backend backend) {
  return backend == Backend::kStageIpm ? "stage-ipm" : "IPOPT";
}

bool BackendFromString(const std::string& name, Backend* backend) {
  return util::EnumFromName(AllBackends(), name, backend);
}

}  // namespace stsopt
