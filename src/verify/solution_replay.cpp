// A solution's drive replay on its own, for drawing it: Verify() keeps only its measures.
#include "model/crane_model.h"
#include "stsopt/verify.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"
#include "util/format.h"
#include "verify/planned_trajectory.h"

namespace stsopt {

Replay DriveReplayOf(const Solution& solution, const ReplayOptions& options) {
  Replay replay;
  const Scenario& scenario = solution.scenario;
  std::string error;
  if (!scenario.IsValid(&error)) {
    replay.failure = "invalid scenario: " + error;
    return replay;
  }
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  if (static_cast<int>(solution.iterate.x.size()) != problem.num_variables()) {
    replay.failure = util::Format(
        "the solution holds %zu NLP variables, its scenario's transcription has %d",
        solution.iterate.x.size(), problem.num_variables());
    return replay;
  }
  const PlannedTrajectory plan(frame, problem, solution.iterate.x.data());
  std::array<double, kReplayStates> start{};  // at rest at the scenario's start, as Verify()
  start[model::kPosition] = scenario.start.x;
  start[model::kDepth] = start[model::kRope] = scenario.start.depth;
  const SpeedReferenceAt reference = [&plan](int k, double t) { return plan.SpeedsAt(k, t); };
  return ReplayDrivesFrom(scenario.crane, start, plan.switch_times(), plan.forces(), reference,
                          SpeedLoopsFor(scenario), options);
}

}  // namespace stsopt
