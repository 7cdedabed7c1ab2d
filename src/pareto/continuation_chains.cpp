#include "pareto/continuation_chains.h"

namespace stsopt::pareto {

std::vector<Chain> PlanChains(int count, int chain_length) {
  std::vector<Chain> chains;
  if (count <= 0 || chain_length <= 0) return chains;
  const int chain_count = (count + chain_length - 1) / chain_length;
  for (int c = 0; c < chain_count; ++c) {
    // Even cut: chain c holds [first, last).
    const int first = static_cast<int>(static_cast<long>(count) * c / chain_count);
    const int last = static_cast<int>(static_cast<long>(count) * (c + 1) / chain_count);
    const int middle = first + (last - first - 1) / 2;
    Chain chain;
    chain.steps.push_back({middle, -1});
    for (int i = middle - 1; i >= first; --i)
      chain.steps.push_back({i, i == middle - 1 ? 0 : static_cast<int>(chain.steps.size()) - 1});
    for (int i = middle + 1; i < last; ++i)
      chain.steps.push_back({i, i == middle + 1 ? 0 : static_cast<int>(chain.steps.size()) - 1});
    chains.push_back(std::move(chain));
  }
  return chains;
}

}  // namespace stsopt::pareto
