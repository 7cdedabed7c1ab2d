// Where each row of IPOPT's augmented system lies in the NLP's stages (nlp::StageStructure), so
// that the stage-ordered LDL^T (linear_solver/stage_ldlt.h) can factor the matrix IPOPT 3.11
// hands its linear solver (as the MA27 triplets). IPOPT orders that system
//   [x without the fixed variables, s, y_c, y_d]:
// the variables with x_l < x_u in the NLP's order (a variable with x_l == x_u is made a
// parameter, IPOPT's default fixed_variable_treatment), one slack per inequality, then the
// multipliers of the equalities (g_l == g_u) and of the inequalities, each in the NLP's order.
// A variable goes to its stage, a slack and both kinds of multiplier to their row's stage.
// docs/performance.md, "IPOPT's augmented system in stage order", says how this was checked.
#pragma once

#include <optional>

#include "linear_solver/stage_ldlt.h"
#include "nlp/problem.h"

namespace stsopt::solver {

struct KktStageOrder {
  linear_solver::StagePartition partition;
  int free_variables = 0, inequalities = 0, equalities = 0;
  int dimension() const { return free_variables + 2 * inequalities + equalities; }
};

// Empty when the problem declares no stage structure.
std::optional<KktStageOrder> IpoptKktStageOrder(const nlp::Problem& problem);

}  // namespace stsopt::solver
