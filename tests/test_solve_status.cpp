// Solve statuses: every name reads back, and IPOPT's Solved_To_Acceptable_Level is a status of
// its own that never counts as a solution (solve, the front, the sweep's warm starts, the CSVs).
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "pareto/point_json.h"
#include "stsopt/convergence.h"
#include "stsopt/io.h"
#include "stsopt/pareto.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt {
namespace {

// Makes IPOPT stop at its first acceptable iterate: `tol` is out of reach and one acceptable
// iterate is enough to give up on it.
std::map<std::string, std::string> StopAtAcceptableLevel() {
  return {{"tol", "1e-20"}, {"acceptable_iter", "1"}};
}

Scenario SmallPaper() {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 10;
  return scenario;
}

TEST(SolveStatusNames, EveryStatusReadsBackAndAcceptableIsNotConverged) {
  std::set<std::string> names;
  for (SolveStatus status : AllSolveStatuses()) {
    SolveStatus read = SolveStatus::kFailed;
    ASSERT_TRUE(SolveStatusFromString(ToString(status), &read)) << ToString(status);
    EXPECT_EQ(read, status);
    names.insert(ToString(status));
    // Through a worker's message too.
    EXPECT_EQ(pareto::StatusFromJson(pareto::Json(ToString(status))), status);
  }
  EXPECT_EQ(names.size(), AllSolveStatuses().size()) << "two statuses share a name";
  SolveStatus acceptable = SolveStatus::kConverged;
  ASSERT_TRUE(SolveStatusFromString("acceptable", &acceptable));
  EXPECT_EQ(acceptable, SolveStatus::kAcceptable);
  SolveSummary summary;
  summary.status = SolveStatus::kAcceptable;
  EXPECT_FALSE(summary.converged());
}

// IPOPT's intermediate callback reaches SolveOptions::progress once per iteration, the start
// (iteration 0) included, with the time going forward.
TEST(SolveProgress, IsReportedForEveryIteration) {
  SolveOptions options;
  std::vector<SolveProgress> seen;
  options.progress = [&seen](const SolveProgress& p) { seen.push_back(p); };
  const Solution solution = Solve(SmallPaper(), options);
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.message;
  ASSERT_EQ(static_cast<int>(seen.size()), solution.summary.iterations + 1);
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].iteration, static_cast<int>(i));
    if (i > 0) EXPECT_GE(seen[i].elapsed, seen[i - 1].elapsed);
  }
  EXPECT_LT(seen.back().infeasibility, 1e-8);
  // In the scenario's own J, not the solver's scaled one: the last iterate is the solution.
  EXPECT_NEAR(seen.back().objective, solution.summary.objective,
              1e-9 * std::fabs(solution.summary.objective));
}

// The deadline is checked after each iteration: a budget shorter than the set-up stops IPOPT at
// its start, with its point but as kTimeLimit, never as a solution; the same solve without a
// budget converges (so the limit, not the problem, stopped it).
TEST(TimeLimit, StopsTheSolveAtTheFirstIterationPastIt) {
  SolveOptions options;
  options.time_limit = 1e-6;
  const Solution stopped = Solve(SmallPaper(), options);
  EXPECT_EQ(stopped.summary.status, SolveStatus::kTimeLimit) << stopped.summary.message;
  EXPECT_FALSE(stopped.summary.converged());
  EXPECT_EQ(stopped.summary.iterations, 0);
  EXPECT_EQ(stopped.summary.solver_status, "User_Requested_Stop");
  EXPECT_NE(stopped.summary.message.find("time limit"), std::string::npos);
  options.time_limit = 0.0;  // none
  const Solution solved = Solve(SmallPaper(), options);
  EXPECT_TRUE(solved.summary.converged()) << solved.summary.message;
  EXPECT_GT(solved.summary.iterations, 0);
}

TEST(TimeLimit, MustBeAFiniteNumberOfSecondsAtLeastZero) {
  for (double bad : {-1.0, std::nan(""), HUGE_VAL}) {
    SolveOptions options;
    options.time_limit = bad;
    std::string error;
    EXPECT_FALSE(options.IsValid(&error)) << bad;
    EXPECT_NE(error.find("time_limit"), std::string::npos) << error;
  }
}

TEST(AcceptableLevel, SolvedToAcceptableLevelIsAcceptableNotConverged) {
  SolveOptions options;
  options.ipopt_options = StopAtAcceptableLevel();
  const Solution solution = Solve(SmallPaper(), options);
  EXPECT_EQ(solution.summary.solver_status, "Solved_To_Acceptable_Level");
  EXPECT_EQ(solution.summary.status, SolveStatus::kAcceptable);
  EXPECT_FALSE(solution.summary.converged());
  EXPECT_NE(solution.summary.message.find("acceptable"), std::string::npos);
  std::string error;
  EXPECT_FALSE(WriteSolution("/tmp/stsopt_never_written", solution, &error));
  EXPECT_NE(error.find("acceptable"), std::string::npos) << error;
}

ParetoPoint Point(double alpha, double time, double energy, SolveStatus status) {
  ParetoPoint p;
  p.alpha = alpha;
  p.status = status;
  p.final_time = time;
  p.energy_hoist = energy;
  return p;
}

TEST(AcceptableLevel, AcceptablePointsAreNotOnTheFront) {
  // The acceptable point beats the converged one in time and energy: it must neither dominate
  // it, nor be compared with it, nor count as converged.
  std::vector<ParetoPoint> points = {Point(0.1, 4.0, 0.10, SolveStatus::kConverged),
                                     Point(0.2, 3.0, 0.05, SolveStatus::kAcceptable),
                                     Point(0.3, 5.0, 0.20, SolveStatus::kAcceptable)};
  MarkDominated(&points);
  for (const ParetoPoint& p : points) EXPECT_FALSE(p.dominated) << p.alpha;
  EXPECT_TRUE(ComputeTradeoffs(points, {0.1, 0.2, 0.3}).empty());
  ParetoFront front;
  front.points = points;
  EXPECT_EQ(front.converged_count(), 1);
  EXPECT_EQ(front.slowest(), &front.points[0]);
  EXPECT_EQ(front.fastest(), &front.points[0]);
}

TEST(AcceptableLevel, SweepFlagsAcceptableInParetoCsvAndNeverWarmStartsFromIt) {
  ParetoOptions options;
  options.alphas = {0.4, 0.5};
  options.highlight = {0.5};
  options.verify = false;
  options.solve.ipopt_options = StopAtAcceptableLevel();
  std::string error;
  const ParetoFront front = SweepParetoFront(SmallPaper(), options, &error);
  ASSERT_EQ(front.points.size(), 2u) << error;
  for (const ParetoPoint& p : front.points) {
    EXPECT_EQ(p.status, SolveStatus::kAcceptable) << p.alpha;
    // No converged neighbour to continue from: the acceptable one is not used.
    EXPECT_EQ(p.start, StartKind::kCold) << p.alpha;
  }
  EXPECT_EQ(front.converged_count(), 0);
  EXPECT_TRUE(front.tradeoffs.empty());
  const std::string csv = ParetoToCsv(front);
  EXPECT_NE(csv.find("\n0.40,acceptable,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0.50,acceptable,"), std::string::npos) << csv;
}

TEST(AcceptableLevel, ConvergenceCsvFlagsAcceptableWithoutNumbers) {
  ConvergenceStudy study;
  study.scenario = SmallPaper();
  ConvergenceCase c;
  c.discretization = study.scenario.discretization;
  c.status = SolveStatus::kAcceptable;
  c.objective = 1.5;
  c.iterations = 36;
  study.cases.push_back(c);
  const std::vector<std::string> lines = testing::SplitLines(ConvergenceToCsv(study));
  ASSERT_EQ(lines.size(), 2u);
  const std::vector<std::string> header = testing::SplitFields(lines[0]);
  const std::vector<std::string> row = testing::SplitFields(lines[1]);
  ASSERT_EQ(row.size(), header.size());
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "status") EXPECT_EQ(row[i], "acceptable");
    if (header[i] == "objective") EXPECT_EQ(row[i], "") << "no numbers for a non-solution";
    if (header[i] == "verified") EXPECT_EQ(row[i], "false");
  }
}

class AcceptableCli : public testing::CliTest {};

TEST_F(AcceptableCli, SolveExitsThreeAndWritesNothing) {
  const testing::Result result =
      Run({"solve", "paper", "--phases", "spatial", "--intervals", "10", "--no-verify", "--out", Out(), "--ipopt-option",
           "tol=1e-20", "--ipopt-option", "acceptable_iter=1"});
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("Solved_To_Acceptable_Level"), std::string::npos) << result.err;
  EXPECT_TRUE(testing::fs::is_empty(work_)) << "nothing written";
}

}  // namespace
}  // namespace stsopt
