// The pieces that span the whole move (transcription/move_piece.h), the DC-bus store and the
// peak grid power, seen through the NLP's grid power rows: every phase's rows sum the store's
// net power of their own move interval, the peak rows hold p above that sum, and the peak's
// guess is the largest grid power of the guess. The sum is evaluated here independently: the
// epigraph polynomials by MoveAuxAt and the store's powers read from its layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "stsopt/scenario.h"
#include "transcription/collocation_problem.h"

namespace stsopt {
namespace {

using transcription::CollocationProblem;

constexpr double kGridLimit = 4.25;  // [W]
constexpr double kAuxiliary = 0.05;  // [W]

Scenario WithEveryPiece(Scenario s) {
  DcBusStorage store;
  store.capacity = 0.8, store.power = 2.0, store.efficiency = 0.81, store.initial_charge = 0.3;
  s.drives.storage = store;
  s.drives.auxiliary_power = kAuxiliary;
  s.objective.peak_weight = 0.05;
  s.limits.grid_power = kGridLimit;
  return s;
}

// The single spatial phase, and five phases (lift, A, spatial, C, lowering), where each phase's
// interval 0 is a different move interval.
std::vector<std::pair<std::string, Scenario>> Cases() {
  Scenario lifts = PaperScenario();
  lifts.start.vertical_travel = 0.1, lifts.end.vertical_travel = 0.1;
  return {{"spatial", WithEveryPiece(PaperScenario(kSpatialPhases))},
          {"five phases", WithEveryPiece(lifts)}};
}

// The grid power rows in row order, which is the move's order of intervals with the start's row
// before the end's (aux_degree 1): the limit's (upper limit - auxiliary) and the peak's (those
// on p).
struct GridRows {
  std::vector<int> limit, peak;
};

GridRows GridRowsOf(const CollocationProblem& problem) {
  const int m = problem.num_constraints();
  std::vector<double> lower(m), upper(m);
  problem.ConstraintBounds(lower.data(), upper.data());
  std::set<int> on_peak;
  const nlp::SparsityPattern& jacobian = problem.JacobianPattern();
  for (int e = 0; e < jacobian.size(); ++e)
    if (jacobian.cols[e] == problem.peak_variable()) on_peak.insert(jacobian.rows[e]);
  GridRows rows;
  for (int j = 0; j < m; ++j) {
    if (lower[j] == -std::numeric_limits<double>::infinity() && upper[j] == kGridLimit - kAuxiliary)
      rows.limit.push_back(j);
  }
  rows.peak.assign(on_peak.begin(), on_peak.end());
  return rows;
}

// z_T + z_H + auxiliary + c_k - d_k at unit coordinate tau of move interval k.
double GridPower(const CollocationProblem& problem, const double* x, int k, double tau) {
  double z[model::kNumDrives];
  problem.MoveAuxAt(x, k, tau, z);
  const transcription::StorageLayout& store = *problem.storage();
  return z[0] + z[1] + kAuxiliary + x[store.charge(k)] - x[store.discharge(k)];
}

TEST(MovePieces, EveryPhasesGridPowerRowsSumTheStoresPowerOfTheirOwnInterval) {
  for (const auto& [name, scenario] : Cases()) {
    std::string error;
    ASSERT_TRUE(scenario.IsValid(&error)) << name << ": " << error;
    const CollocationProblem problem(scenario);
    ASSERT_EQ(scenario.discretization.aux_degree, 1);
    const int intervals = problem.num_move_intervals();
    const GridRows rows = GridRowsOf(problem);
    ASSERT_EQ(rows.limit.size(), 2u * intervals) << name;
    ASSERT_EQ(rows.peak.size(), 2u * intervals) << name;

    // Away from the guess, with the store's powers different in every interval.
    const int n = problem.num_variables();
    std::vector<double> x(n);
    problem.InitialPoint(x.data());
    for (int i = 0; i < n; ++i) x[i] += 1e-3 * std::sin(0.37 * i + 1.0) * (1.0 + std::fabs(x[i]));
    const transcription::StorageLayout& store = *problem.storage();
    for (int k = 0; k < intervals; ++k) {
      x[store.charge(k)] = 0.3 + 0.01 * k;
      x[store.discharge(k)] = 0.2 + 0.007 * (k % 5);
    }
    x[problem.peak_variable()] = 7.0;
    std::vector<double> g(problem.num_constraints());
    problem.Constraints(x.data(), g.data());

    for (int k = 0; k < intervals; ++k) {
      for (int end = 0; end < 2; ++end) {
        const double tau = end;
        const double expected = GridPower(problem, x.data(), k, tau);
        const double tolerance = 1e-12 * (1.0 + std::fabs(expected));
        // The limit row holds the grid power less the auxiliaries (in its bound).
        EXPECT_NEAR(g[rows.limit[2 * k + end]] + kAuxiliary, expected, tolerance)
            << name << ": interval " << k << " tau " << tau;
        // The peak row holds p - (the grid power less the auxiliaries) >= auxiliaries.
        EXPECT_NEAR(x[problem.peak_variable()] - g[rows.peak[2 * k + end]], expected - kAuxiliary,
                    tolerance)
            << name << ": interval " << k << " tau " << tau;
        EXPECT_NEAR(problem.GridPowerAt(x.data(), k, tau), expected, tolerance)
            << name << ": interval " << k << " tau " << tau;
      }
    }
  }
}

TEST(MovePieces, ThePeaksGuessIsTheGuessesLargestGridPower) {
  for (const auto& [name, scenario] : Cases()) {
    const CollocationProblem problem(scenario);
    const GridRows rows = GridRowsOf(problem);
    std::vector<double> x(problem.num_variables()), g(problem.num_constraints());
    problem.InitialPoint(x.data());
    problem.Constraints(x.data(), g.data());
    // Every peak row met at the guess, and the tightest one exactly (to rounding).
    const double peak = x[problem.peak_variable()];
    double least = std::numeric_limits<double>::infinity();
    for (int row : rows.peak) least = std::min(least, g[row] - kAuxiliary);
    EXPECT_NEAR(least, 0.0, 1e-12 * peak) << name;
    double largest = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < problem.num_move_intervals(); ++k)
      for (double tau : {0.0, 1.0}) largest = std::max(largest, GridPower(problem, x.data(), k, tau));
    EXPECT_NEAR(peak, largest, 1e-12 * largest) << name;
  }
}

}  // namespace
}  // namespace stsopt
