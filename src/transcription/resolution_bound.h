// The resolution bound a problem is built with (interval_duration_rows.h): the scenario's
// discretization.max_interval_periods, or, when that is absent, the move has time phases at
// its rest points (the default "timed_ends") and the objective prices a second far below the
// joules of a move (no `objective` block at crane scale: move_scale.h's EnergyOutweighsTime,
// as for objective_advice.h's warning), an automatic one. Such an objective's optimum is a
// move of minutes; unbounded, its intervals stretch over whole sway periods and the NLP finds
// moves the crane cannot make (README, "The resolution bound").
#pragma once

#include <optional>

#include "stsopt/scenario.h"

namespace stsopt::transcription {

// [sway periods] The automatic bound. Measured on tests/data/real40t-unit.json (timed ends,
// N 30, d 2, cold): at 0.25 the plans at alpha 0.1-0.99 are verified; at 0.5 the drive replay
// runs 25 cm into a stack at alpha 0.1, 0.5 and 0.9 (2.9 m behind the plan's position).
constexpr double kAutomaticIntervalPeriods = 0.25;

// The bound in force, absent for none.
std::optional<double> ResolutionBoundOf(const Scenario& scenario);
bool HasAutomaticResolutionBound(const Scenario& scenario);
// The scenario with discretization.max_interval_periods set to ResolutionBoundOf.
Scenario WithResolutionBound(Scenario scenario);

}  // namespace stsopt::transcription
