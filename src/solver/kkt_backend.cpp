#include "solver/kkt_backend.h"

#include <IpOptionsList.hpp>

#include <optional>

#include "linear_solver/ma27_api.h"
#include "solver/kkt_stage_order.h"

namespace stsopt::solver {

void ConfigureKktSolver(Backend backend, Ipopt::OptionsList* options) {
  switch (backend) {
    case Backend::kIpoptMumps:
    case Backend::kStageIpm:  // not IPOPT (ip_algorithm/); IPOPT would fall back to MUMPS
      options->SetStringValue("linear_solver", "mumps");
      return;
    case Backend::kIpoptLdl:
    case Backend::kIpoptStage:
      linear_solver::InstallMa27Api();
      options->SetStringValue("linear_solver", "ma27");
      // IPOPT's default scaling for MA27 is HSL's MC19, which is not here (and MUMPS runs
      // unscaled too).
      options->SetStringValue("linear_system_scaling", "none");
      return;
  }
}

struct KktSolverSession::State {
  linear_solver::Ma27InstanceScope instances;
  std::optional<linear_solver::Ma27StageOrderScope> stages;
};

KktSolverSession::KktSolverSession(Backend backend, const nlp::Problem& problem) {
  if (backend == Backend::kIpoptMumps) return;
  state_ = std::make_unique<State>();
  if (backend != Backend::kIpoptStage) return;
  if (std::optional<KktStageOrder> order = IpoptKktStageOrder(problem))
    state_->stages.emplace(std::move(order->partition));
}

KktSolverSession::~KktSolverSession() = default;

}  // namespace stsopt::solver
