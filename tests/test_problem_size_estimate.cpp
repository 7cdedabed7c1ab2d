// EstimateProblemSize against the sizes of the transcription actually built, and the memory
// check of Solve that uses it: refused before anything is built, naming the field.
#include <chrono>
#include <string>

#include <gtest/gtest.h>

#include "stsopt/io.h"
#include "stsopt/problem_size_estimate.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"

namespace stsopt {
namespace {

struct Built {
  double variables, constraints, jacobian_nonzeros, hessian_nonzeros;
};

Built BuiltSizes(const Scenario& scenario) {
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  return {double(problem.num_variables()), double(problem.num_constraints()),
          double(problem.JacobianPattern().size()), double(problem.HessianPattern().size())};
}

Scenario Preset(const char* name) {
  Scenario scenario;
  std::string error;
  EXPECT_TRUE(LoadScenario(name, &scenario, &error)) << error;
  return scenario;
}

struct EstimateCase {
  const char* label;
  Scenario scenario;
};

std::vector<EstimateCase> Cases(int intervals) {
  std::vector<EstimateCase> cases;
  const auto add = [&](const char* label, Scenario scenario, int degree, int aux_degree) {
    scenario.discretization.intervals = intervals;
    scenario.discretization.degree = degree;
    scenario.discretization.aux_degree = aux_degree;
    cases.push_back({label, scenario});
  };
  add("paper d1", PaperScenario(kSpatialPhases), 1, 1);
  add("paper d3 aux0", PaperScenario(kSpatialPhases), 3, 0);
  Scenario graded = PaperScenario(kSpatialPhases);
  graded.discretization.grid = kGradedGrid;
  add("paper graded d2 aux2", graded, 2, 2);
  Scenario timed = PaperScenario(kSpatialPhases);
  timed.discretization.phases = kTimedEndsPhases;
  add("paper timed ends d2", timed, 2, 1);
  // Crane scale: container footprint, drive limits, a loading move (mirrored).
  add("megamax-load", Preset("megamax-load"), 1, 1);
  // The vertical time phases before A and after C.
  Scenario lifted = PaperScenario(kSpatialPhases);
  lifted.discretization.phases = kTimedEndsPhases;
  lifted.start.vertical_travel = 0.02;
  lifted.end.vertical_travel = 0.02;
  add("paper lift and lower d1", lifted, 1, 1);
  return cases;
}

void ExpectWithin(double estimate, double built, double share, const std::string& what) {
  EXPECT_GE(estimate, built * (1.0 - share)) << what << ": estimate " << estimate;
  EXPECT_LE(estimate, built * (1.0 + share)) << what << ": estimate " << estimate;
}

// Up to 32 intervals the estimate is the transcription itself.
TEST(ProblemSizeEstimate, IsExactForSmallTranscriptions) {
  for (const EstimateCase& c : Cases(24)) {
    const ProblemSizeEstimate estimate = EstimateProblemSize(c.scenario);
    const Built built = BuiltSizes(c.scenario);
    EXPECT_EQ(estimate.variables, built.variables) << c.label;
    EXPECT_EQ(estimate.constraints, built.constraints) << c.label;
    EXPECT_EQ(estimate.jacobian_nonzeros, built.jacobian_nonzeros) << c.label;
    EXPECT_EQ(estimate.hessian_nonzeros, built.hessian_nonzeros) << c.label;
  }
}

// Extrapolated from 16 and 32 intervals to 100 and 400: within 5 % of what is then built.
TEST(ProblemSizeEstimate, ExtrapolatesToTheSizesOfLargeTranscriptions) {
  for (int intervals : {100, 400}) {
    for (const EstimateCase& c : Cases(intervals)) {
      const std::string what = std::string(c.label) + ", N " + std::to_string(intervals);
      const ProblemSizeEstimate estimate = EstimateProblemSize(c.scenario);
      const Built built = BuiltSizes(c.scenario);
      ExpectWithin(estimate.variables, built.variables, 0.05, what + ", variables");
      ExpectWithin(estimate.constraints, built.constraints, 0.05, what + ", constraints");
      ExpectWithin(estimate.jacobian_nonzeros, built.jacobian_nonzeros, 0.05,
                   what + ", Jacobian");
      ExpectWithin(estimate.hessian_nonzeros, built.hessian_nonzeros, 0.05, what + ", Hessian");
    }
  }
}

// The bytes follow the sizes: twice the intervals, about twice the memory.
TEST(ProblemSizeEstimate, BytesGrowInProportionToTheIntervals) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 1000;
  const double thousand = EstimateProblemSize(scenario).bytes;
  scenario.discretization.intervals = 2000;
  const double two_thousand = EstimateProblemSize(scenario).bytes;
  EXPECT_NEAR(two_thousand / thousand, 2.0, 0.02);
}

TEST(ProblemSizeEstimate, TheLargestDiscretizationIsEstimatedInMilliseconds) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = kMaxIntervals;
  scenario.discretization.degree = kMaxDegree;
  scenario.discretization.aux_degree = kMaxAuxDegree;
  const auto start = std::chrono::steady_clock::now();
  const ProblemSizeEstimate estimate = EstimateProblemSize(scenario);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0);
  // 5000 intervals of 5 nodes of 10 states, 2 inputs and 2 x 4 epigraph coefficients, and
  // the first node's 10 states (transcription/variable_layout.h).
  EXPECT_NEAR(estimate.variables, 5000.0 * (5 * 10 + 2 + 8) + 10, 1.0);
}

TEST(MemoryEstimate, AboveTheLimitIsRefusedNamingTheIntervalsAndTheGiB) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 2000;
  const double bytes = EstimateProblemSize(scenario).bytes;
  std::string error;
  EXPECT_TRUE(CheckMemoryEstimate(scenario, 2.0 * bytes, &error)) << error;
  EXPECT_FALSE(CheckMemoryEstimate(scenario, 0.5 * bytes, &error));
  EXPECT_EQ(error.rfind("discretization.intervals: 2000 intervals of degree 1", 0), 0u) << error;
  EXPECT_NE(error.find(" GiB for IPOPT"), std::string::npos) << error;
  EXPECT_NE(error.find("more than the memory limit"), std::string::npos) << error;
}

TEST(MemoryEstimate, SolveRefusesBeforeBuildingAnything) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = kMaxIntervals;
  SolveOptions options;
  options.memory_limit = 1024.0 * 1024.0;  // 1 MiB: less than any transcription
  const auto start = std::chrono::steady_clock::now();
  const Solution solution = Solve(scenario, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(solution.summary.status, SolveStatus::kInvalidInput);
  EXPECT_EQ(solution.summary.message.rfind("discretization.intervals: 5000 intervals", 0), 0u)
      << solution.summary.message;
  EXPECT_EQ(solution.summary.num_variables, 0);  // no transcription was built
  EXPECT_LT(seconds, 1.0);
}

TEST(MemoryEstimate, NegativeOrNonFiniteLimitIsRefusedByTheOptions) {
  SolveOptions options;
  std::string error;
  options.memory_limit = -1.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error.rfind("memory_limit: must be a finite number >= 0", 0), 0u) << error;
}

TEST(MemoryEstimate, TheMachineReportsItsAvailableMemory) {
  EXPECT_GT(AvailableMemoryBytes(), 0.0);  // Linux: /proc/meminfo has MemAvailable
}

}  // namespace
}  // namespace stsopt
