// A whole bay (issue 13; README, "Bay plans"): a ship's rows of boxes, the quay's lanes, the
// spreader, and the order of the moves. Each move is a laden leg and, before every move but the
// first, the empty spreader's leg back to the pick: each leg is one Scenario, solved by Solve().
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "stsopt/scenario.h"

namespace stsopt {

// [m] the width of an ISO box, a row's default cell width.
inline constexpr double kIsoContainerWidth = 2.438;
// [m] boxes whose tops are this close are one tier (the discharge order's rule).
inline constexpr double kTierTolerance = 0.01;

// Upper bounds of BayIsValid, so that a typo or a generated file fails at once (exit 2) instead
// of building thousands of legs. Each leaves ample room: a mega-max ship has about 25 rows and
// 24 tiers (hold and deck), some 600 boxes a bay, and a crane serves a few lanes.
inline constexpr int kMaxBayRows = 100;
inline constexpr int kMaxBayBoxes = 2000;  // aboard and on the lanes together
inline constexpr int kMaxBayLanes = 20;
inline constexpr int kMaxBayMoves = 2 * kMaxBayBoxes;  // an explicit list

// The payload mass comes per box, not from the crane.
struct BayCrane {
  double trolley_mass = 0.0;  // [kg]
  double gravity = 9.81;      // [m/s^2]
};

struct BayBox {
  double mass = 0.0;    // [kg] the box with its cargo
  double height = 0.0;  // [m]
  // Only for a lane's box with "sequence": "load": the index of the ship row it is loaded onto.
  int row = -1;
};

// A row (a cell) of the bay: its boxes stand on `base` (hatch cover or tank top), centred at x.
struct ShipRow {
  double x = 0.0;                     // [m] the cell's centre
  double base = 0.0;                  // [m] above the ground, >= 0
  double width = kIsoContainerWidth;  // [m] the cell's width: every box of the row is that wide
  std::vector<BayBox> boxes;          // bottom to top
};

// The cell guides of a hold: a box whose bottom is below their top is lifted (or lowered)
// straight up to it (down from it) with the trolley still, the scenario's start.lift /
// end.lower; needs "phases": "timed_ends".
struct ShipHold {
  double cell_guide_top = 0.0;  // [m] above the ground
};

struct Ship {
  std::vector<ShipRow> rows;
  std::optional<ShipHold> hold;
};

// A set-down point on the quay: a truck or a cassette whose deck, `surface` high and `width`
// wide, is a stack of every leg. A box set down there leaves before the next laden leg.
struct QuayLane {
  double x = 0.0;                     // [m] the deck's centre
  double surface = 0.0;               // [m] above the ground, >= 0
  double width = kIsoContainerWidth;  // [m] of the deck
  // The boxes waiting there, first taken first: with "load" (each names its row) or an explicit
  // sequence; none with "discharge".
  std::vector<BayBox> boxes;
};

struct Spreader {
  double mass = 0.0;   // [kg] > 0: the payload of an empty leg, added to every box's mass
  double width = 0.0;  // [m] > 0: the empty leg's footprint
  // [m] > 0, of the spreader's bottom face to its top; absent: not checked against the rail
  // (the empty leg's footprint is then limits.min_depth high).
  std::optional<double> height;
  // [m/s] > 0: the empty leg's rope speed limit (an empty spreader hoists faster); absent:
  // limits.hoist_speed.
  std::optional<double> hoist_speed;
};

// Where a move picks up or sets down: a ship row or a quay lane, by index.
struct BayPlace {
  enum class Kind { kRow, kLane };
  Kind kind = Kind::kRow;
  int index = 0;
  bool operator==(const BayPlace& other) const {
    return kind == other.kind && index == other.index;
  }
};
// "ship.rows[2]", "quay.lanes[0]".
std::string PlaceName(const BayPlace& place);

// "discharge": every box aboard to the quay; "load": every lane's box onto its row; "moves":
// the explicit list, each from a row to a lane (its top box) or from a lane to a row (the lane's
// next box).
inline constexpr const char* kDischargeSequence = "discharge";
inline constexpr const char* kLoadSequence = "load";
inline constexpr const char* kExplicitSequence = "moves";

struct BayMove {
  BayPlace from, to;
};

struct BaySequence {
  std::string kind = kDischargeSequence;
  std::vector<BayMove> moves;  // kExplicitSequence only
};

struct Bay {
  std::string name = "bay";
  BayCrane crane;
  Regeneration regeneration;
  Drives drives;  // without storage: a charge would carry from leg to leg
  double rail_height = 0.0;
  Limits limits;
  Discretization discretization;
  ObjectiveScales objective;
  double alpha = 0.5;
  Spreader spreader;
  Ship ship;
  std::vector<Stack> obstacles;  // fixed stacks: hull side, lashing bridges, hatch covers
  std::vector<QuayLane> lanes;   // quay.lanes
  BaySequence sequence;
};

// Parses a bay from JSON text (README, "Bay plans"), strictly like ParseScenario, and checks
// it with BayIsValid. On failure returns false and names the field in *error.
bool ParseBay(const std::string& json_text, Bay* bay, std::string* error);
// ParseBay of a file; errors start with its path.
// *source, when given, receives the file's text.
bool LoadBay(const std::string& path, Bay* bay, std::string* error, std::string* source = nullptr);

// Checks the bay's own fields (spreader, rows, boxes, lanes, obstacles, hold, sequence), then
// that every leg is a scenario Solve() accepts (PlanLegs); names the field on failure.
bool BayIsValid(const Bay& bay, std::string* error);

// One move of the plan, in order.
struct ResolvedMove {
  BayPlace from, to;
  BayBox box;
  std::string box_name;  // "ship.rows[1].boxes[2]" or "quay.lanes[0].boxes[1]"
};

// The moves in order. Discharge: the highest box top first; among the tops within
// kTierTolerance of it the row nearest the quay (the lanes' mean x), then the lower index; move
// k goes to lane k mod (number of lanes). Load: the lanes' boxes stacked on their rows (lane by
// lane, each lane's in order) make the final stowage; the moves are the reverse of its
// discharge order, the boxes aboard from the start left out. Explicit: as listed.
bool ResolveMoves(const Bay& bay, std::vector<ResolvedMove>* moves, std::string* error);

enum class LegKind { kLaden, kEmpty };
const char* ToString(LegKind kind);  // "laden", "empty"

struct BayLeg {
  int move = 0;  // index into ResolveMoves' list; an empty leg goes to that move's pick
  LegKind kind = LegKind::kLaden;
  BayPlace from, to;
  std::string box;            // the box carried (laden) or about to be picked (empty)
  double payload_mass = 0.0;  // [kg] box + spreader, or the spreader alone
  Scenario scenario;
};

// The 2n - 1 legs of n moves: laden, empty back to the next pick, laden, ... Each laden leg
// carries box + spreader with the box's footprint (its row's width, its height); each empty
// leg the spreader alone, with its width and hoist speed. The stacks are the rows with the
// boxes still aboard (not the one being carried), the fixed obstacles, the lanes' decks and,
// under the spreader of an empty leg at a lane, the box it has just set down or is about to
// pick; max-combined where they overlap and clipped to the leg's travel. At each end the leg
// rises (start.lift) or descends (end.lower) straight up to the cell guides' top in a hold and,
// with timed ends, at least as far as its time phase needs to clear the stacks beside it
// (limits.clearance above the highest in its window). Every leg passes Solve()'s input checks
// (CheckSolvable); the first that does not is named in *error.
bool PlanLegs(const Bay& bay, std::vector<BayLeg>* legs, std::string* error);

}  // namespace stsopt
