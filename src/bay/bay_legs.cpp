// A bay's moves as legs, each one Scenario (README, "Bay plans").
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "bay/stowage.h"
#include "stsopt/bay.h"
#include "stsopt/solve.h"
#include "transcription/phase_plan.h"
#include "transcription/solver_frame.h"
#include "validation_messages.h"

namespace stsopt {
namespace bay {
namespace {

// Overlapping stacks (a box on a lane over a fixed obstacle there) max-combined into the
// sorted, non-overlapping profile a scenario takes, clipped to [from, to].
std::vector<Stack> Profile(const std::vector<Stack>& stacks, double from, double to) {
  std::vector<Stack> clipped;
  std::vector<double> edges;
  for (const Stack& stack : stacks) {
    const Stack inside{std::max(stack.from, from), std::min(stack.to, to), stack.height};
    if (!(inside.from < inside.to) || inside.height <= 0.0) continue;
    clipped.push_back(inside);
    edges.push_back(inside.from);
    edges.push_back(inside.to);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<Stack> profile;
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    double height = 0.0;
    for (const Stack& stack : clipped) {
      if (stack.from <= edges[i] && stack.to >= edges[i + 1]) height = std::max(height, stack.height);
    }
    if (height <= 0.0) continue;
    if (!profile.empty() && profile.back().to == edges[i] && profile.back().height == height) {
      profile.back().to = edges[i + 1];
    } else {
      profile.push_back({edges[i], edges[i + 1], height});
    }
  }
  return profile;
}

// What every leg shares: the crane, its drives and limits, the discretization and objective.
Scenario LegTemplate(const Bay& bay) {
  Scenario scenario;
  scenario.crane.trolley_mass = bay.crane.trolley_mass;
  scenario.crane.gravity = bay.crane.gravity;
  scenario.regeneration = bay.regeneration;
  scenario.drives = bay.drives;
  scenario.rail_height = bay.rail_height;
  scenario.limits = bay.limits;
  scenario.discretization = bay.discretization;
  scenario.objective = bay.objective;
  scenario.alpha = bay.alpha;
  return scenario;
}

double PlaceX(const Bay& bay, const BayPlace& place) {
  return place.kind == BayPlace::Kind::kRow ? bay.ship.rows[place.index].x
                                            : bay.lanes[place.index].x;
}

// At rest with the bottom face `bottom` above the ground at `place`; in a hold's cell guides
// the straight lift (or lowering) up to their top.
RestPoint RestAt(const Bay& bay, const BayPlace& place, double bottom) {
  RestPoint point;
  point.x = PlaceX(bay, place);
  point.depth = bay.rail_height - bottom;
  if (place.kind == BayPlace::Kind::kRow && bay.ship.hold &&
      bottom < bay.ship.hold->cell_guide_top) {
    point.vertical_travel = bay.ship.hold->cell_guide_top - bottom;
  }
  return point;
}

// The cell width of the row a move picks from or sets down on: its box's width.
double BoxWidth(const Bay& bay, const ResolvedMove& move) {
  const BayPlace& row = move.from.kind == BayPlace::Kind::kRow ? move.from : move.to;
  return bay.ship.rows[row.index].width;
}

// The stacks of a leg from `start` to `end` with a footprint `width` wide.
void SetStacks(const Bay& bay, const Stowage& stowage, std::vector<Stack> extra, double width,
               Scenario* scenario) {
  std::vector<Stack> stacks = stowage.RowStacks();
  stacks.insert(stacks.end(), bay.obstacles.begin(), bay.obstacles.end());
  for (const QuayLane& lane : bay.lanes)
    stacks.push_back({lane.x - 0.5 * lane.width, lane.x + 0.5 * lane.width, lane.surface});
  stacks.insert(stacks.end(), extra.begin(), extra.end());
  const double half_width = 0.5 * width;
  scenario->stacks =
      Profile(stacks, std::min(scenario->start.x, scenario->end.x) - half_width,
              std::max(scenario->start.x, scenario->end.x) + half_width);
}

// The box standing on a lane under the empty spreader, and the height of its top.
double LaneBoxTop(const Bay& bay, const BayPlace& lane, const ResolvedMove& move,
                  std::vector<Stack>* stacks) {
  const double top = bay.lanes[lane.index].surface + move.box.height;
  const double half_width = 0.5 * BoxWidth(bay, move);
  const double x = bay.lanes[lane.index].x;
  stacks->push_back({x - half_width, x + half_width, top});
  return top;
}

// Each end's vertical travel: the hold's, or more where the time phase needs it.
void SetVerticalTravel(Scenario* scenario) {
  if (!scenario->IsValid(nullptr)) return;  // CheckSolvable names what is wrong
  const transcription::VerticalTravel least =
      transcription::LeastVerticalTravel(transcription::SolverFrame(*scenario).scenario());
  scenario->start.vertical_travel = std::max(scenario->start.vertical_travel, least.lift);
  scenario->end.vertical_travel = std::max(scenario->end.vertical_travel, least.lower);
}

std::string LegLabel(const BayLeg& leg) {
  return "move " + std::to_string(leg.move + 1) + ", " + ToString(leg.kind) + " leg (" +
         (leg.kind == LegKind::kLaden ? leg.box : "to pick " + leg.box) + ", " +
         PlaceName(leg.from) + " to " + PlaceName(leg.to) + ")";
}

BayLeg LadenLeg(const Bay& bay, int index, const ResolvedMove& move, Stowage* stowage) {
  BayLeg leg{index, LegKind::kLaden, move.from, move.to, move.box_name,
             move.box.mass + bay.spreader.mass, LegTemplate(bay)};
  Scenario& scenario = leg.scenario;
  scenario.crane.payload_mass = leg.payload_mass;
  scenario.container = Container{BoxWidth(bay, move), move.box.height};
  if (move.from.kind == BayPlace::Kind::kRow) {
    stowage->Remove(move.from.index);  // the box carried is no obstacle
    scenario.start = RestAt(bay, move.from, stowage->TopOf(move.from.index));
    scenario.end = RestAt(bay, move.to, bay.lanes[move.to.index].surface);
  } else {
    scenario.start = RestAt(bay, move.from, bay.lanes[move.from.index].surface);
    scenario.end = RestAt(bay, move.to, stowage->TopOf(move.to.index));
  }
  SetStacks(bay, *stowage, {}, scenario.container->width, &scenario);
  SetVerticalTravel(&scenario);
  if (move.to.kind == BayPlace::Kind::kRow)
    stowage->Add(move.to.index, {move.box, move.box_name, move.from});
  return leg;
}

// From where `previous` set its box down to where `next` picks its box up.
BayLeg EmptyLeg(const Bay& bay, int index, const ResolvedMove& previous, const ResolvedMove& next,
                const Stowage& stowage) {
  BayLeg leg{index, LegKind::kEmpty, previous.to, next.from, next.box_name, bay.spreader.mass,
             LegTemplate(bay)};
  Scenario& scenario = leg.scenario;
  scenario.crane.payload_mass = leg.payload_mass;
  scenario.container = Container{bay.spreader.width,
                                 bay.spreader.height.value_or(bay.limits.min_depth)};
  if (bay.spreader.hoist_speed) scenario.limits.hoist_speed = bay.spreader.hoist_speed;
  std::vector<Stack> lane_boxes;
  const double start_bottom = previous.to.kind == BayPlace::Kind::kRow
                                  ? stowage.TopOf(previous.to.index)
                                  : LaneBoxTop(bay, previous.to, previous, &lane_boxes);
  const double end_bottom = next.from.kind == BayPlace::Kind::kRow
                                ? stowage.TopOf(next.from.index)
                                : LaneBoxTop(bay, next.from, next, &lane_boxes);
  scenario.start = RestAt(bay, previous.to, start_bottom);
  scenario.end = RestAt(bay, next.from, end_bottom);
  SetStacks(bay, stowage, std::move(lane_boxes), bay.spreader.width, &scenario);
  SetVerticalTravel(&scenario);
  return leg;
}

}  // namespace
}  // namespace bay

bool PlanLegs(const Bay& bay, std::vector<BayLeg>* legs, std::string* error) {
  std::vector<ResolvedMove> moves;
  if (!ResolveMoves(bay, &moves, error)) return false;
  bay::Stowage stowage(bay.ship);
  std::vector<BayLeg> planned;
  // Each leg checked as it is built: a bad one is refused before the rest are made.
  const auto add = [&](BayLeg leg) {
    leg.scenario.name =
        bay.name + "-move-" + std::to_string(leg.move + 1) + "-" + ToString(leg.kind);
    std::string leg_error;
    if (!CheckSolvable(leg.scenario, &leg_error))
      return validation::Fail(error, bay::LegLabel(leg) + ": " + leg_error);
    planned.push_back(std::move(leg));
    return true;
  };
  for (size_t m = 0; m < moves.size(); ++m) {
    const int index = static_cast<int>(m);
    if (m > 0 && !add(bay::EmptyLeg(bay, index, moves[m - 1], moves[m], stowage))) return false;
    if (!add(bay::LadenLeg(bay, index, moves[m], &stowage))) return false;
  }
  *legs = std::move(planned);
  return true;
}

}  // namespace stsopt
