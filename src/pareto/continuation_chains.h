// Which alpha starts from which: the continuation order of a sweep, fixed by the alphas alone.
#pragma once

#include <vector>

namespace stsopt::pareto {

// One chain: a run of neighbouring alphas (indices into the sorted alphas). steps[0] is the
// cold-started middle; every later step names the step it continues from.
struct ChainStep {
  int alpha_index = 0;
  int continues_from = -1;  // position in `steps` of the neighbour, -1 for the cold start
};

struct Chain {
  std::vector<ChainStep> steps;
};

// Cuts `count` sorted alphas into contiguous chains of at most `chain_length` (as even as
// possible); each starts at its middle and walks down to its first alpha, then up to its last.
std::vector<Chain> PlanChains(int count, int chain_length);

}  // namespace stsopt::pareto
