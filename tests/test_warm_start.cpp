// Warm starts of Solve(): from the primal and dual point, from the primal point alone (IPOPT
// estimates the multipliers), and refused when only some multipliers are given.
#include <string>

#include <gtest/gtest.h>

#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt {
namespace {

Scenario PaperAt(double alpha) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.alpha = alpha;
  return scenario;
}

// The paper at N 100, alpha 0.5 (68 iterations cold), solved once.
const Solution& ColdHalf() {
  static const Solution solution = Solve(PaperAt(0.5), SolveOptions{});
  return solution;
}

NlpIterate PrimalOnly(const NlpIterate& iterate) {
  NlpIterate primal;
  primal.x = iterate.x;
  return primal;
}

class WarmStart : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ColdHalf().summary.converged()) << ColdHalf().summary.FullReport();
  }
};

TEST_F(WarmStart, PrimalOnlyFromTheSolutionStaysThere) {
  // Before: Unrecoverable_Exception (get_starting_point refused to start without duals).
  const NlpIterate primal = PrimalOnly(ColdHalf().iterate);
  const Solution warm = Solve(PaperAt(0.5), SolveOptions{}, &primal);
  ASSERT_TRUE(warm.summary.converged()) << warm.summary.FullReport();
  EXPECT_LT(warm.summary.iterations, ColdHalf().summary.iterations / 4);  // 8 against 68
  EXPECT_NEAR(warm.summary.objective, ColdHalf().summary.objective, 1e-7);
  // It gives multipliers of its own, so that the next warm start can be primal-dual.
  EXPECT_EQ(warm.iterate.constraint_multipliers.size(),
            ColdHalf().iterate.constraint_multipliers.size());
}

TEST_F(WarmStart, PrimalOnlyFromANeighbourBeatsACold) {
  const Solution cold = Solve(PaperAt(0.45), SolveOptions{});
  ASSERT_TRUE(cold.summary.converged()) << cold.summary.FullReport();
  const NlpIterate primal = PrimalOnly(ColdHalf().iterate);
  const Solution warm = Solve(PaperAt(0.45), SolveOptions{}, &primal);
  ASSERT_TRUE(warm.summary.converged()) << warm.summary.FullReport();
  EXPECT_LT(warm.summary.iterations, cold.summary.iterations / 2);  // 8 against 86
  EXPECT_NEAR(warm.summary.objective, cold.summary.objective, 1e-7);
}

TEST_F(WarmStart, PrimalDualFromTheSolutionTakesAnIterationOrTwo) {
  const Solution warm = Solve(PaperAt(0.5), SolveOptions{}, &ColdHalf().iterate);
  ASSERT_TRUE(warm.summary.converged()) << warm.summary.FullReport();
  EXPECT_LE(warm.summary.iterations, 2);
  EXPECT_NEAR(warm.summary.objective, ColdHalf().summary.objective, 1e-9);
}

TEST_F(WarmStart, SomeMultipliersWithoutTheOthersAreRefusedNamingTheArray) {
  // Before: empty upper multipliers were copied unchecked (past the end of the vector: 76
  // iterations here instead of 3, 874 in the review), and empty lower or constraint
  // multipliers ended in Unrecoverable_Exception.
  struct Case {
    void (*change)(NlpIterate&);
    const char* field;
  };
  const Case cases[] = {
      {[](NlpIterate& w) { w.bound_multipliers_upper.clear(); }, "bound_multipliers_upper"},
      {[](NlpIterate& w) { w.bound_multipliers_lower.clear(); }, "bound_multipliers_lower"},
      {[](NlpIterate& w) { w.constraint_multipliers.pop_back(); }, "constraint_multipliers"},
      {[](NlpIterate& w) { w.bound_multipliers_upper.push_back(0); }, "bound_multipliers_upper"},
  };
  for (const Case& c : cases) {
    NlpIterate warm_start = ColdHalf().iterate;
    c.change(warm_start);
    const Solution s = Solve(PaperAt(0.45), SolveOptions{}, &warm_start);
    EXPECT_EQ(s.summary.status, SolveStatus::kInvalidInput) << c.field;
    EXPECT_EQ(s.summary.iterations, 0) << c.field;
    EXPECT_NE(s.summary.message.find(c.field), std::string::npos) << s.summary.message;
    EXPECT_TRUE(s.trajectory.empty());
  }
}

TEST_F(WarmStart, ForcingWarmStartInitPointWithoutMultipliersSaysWhy) {
  const NlpIterate primal = PrimalOnly(ColdHalf().iterate);
  SolveOptions options;
  options.ipopt_options["warm_start_init_point"] = "yes";
  const Solution s = Solve(PaperAt(0.5), options, &primal);
  EXPECT_FALSE(s.summary.converged());
  EXPECT_NE(s.summary.message.find("warm_start_init_point"), std::string::npos)
      << s.summary.message;
}

// Issue 15: mu_init on warm starts did nothing under the adaptive rule; what does take effect is
// keeping it out of its monotone fall-back (and mu <= 1e-4). Measured on the chain 0.93 (cold)
// -> 0.87: 149 warm iterations with the cold start's rule, 93 with the warm start's.
TEST_F(WarmStart, AChainDownTheHardEndTakesFewerIterationsThanWithTheColdRule) {
  const Solution start = Solve(PaperAt(0.93), SolveOptions{});
  ASSERT_TRUE(start.summary.converged()) << start.summary.FullReport();
  SolveOptions cold_rule;  // the adaptive rule's IPOPT defaults, as on a cold start
  cold_rule.ipopt_options = {{"adaptive_mu_globalization", "obj-constr-filter"},
                             {"mu_max", "1e5"}};
  const auto chain_iterations = [&](const SolveOptions& options) {
    int iterations = 0;
    NlpIterate previous = start.iterate;
    for (double alpha : {0.92, 0.91, 0.90, 0.89, 0.88, 0.87}) {
      const Solution s = Solve(PaperAt(alpha), options, &previous);
      EXPECT_TRUE(s.summary.converged()) << alpha << ": " << s.summary.FullReport();
      iterations += s.summary.iterations;
      previous = s.iterate;
    }
    return iterations;
  };
  const int ours = chain_iterations(SolveOptions{});
  const int with_cold_rule = chain_iterations(cold_rule);
  EXPECT_LT(ours, 0.8 * with_cold_rule) << ours << " against " << with_cold_rule;
}

}  // namespace
}  // namespace stsopt
