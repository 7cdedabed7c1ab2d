// A bay's own fields (README, "Bay plans"); the legs are checked as scenarios by PlanLegs.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bay/stowage.h"
#include "stsopt/bay.h"
#include "validation_messages.h"

namespace stsopt {
namespace bay {
namespace {

using validation::Fail;
using validation::FormatNumber;
using validation::Got;

std::string BoxPath(const std::string& holder, size_t index) {
  return holder + ".boxes[" + std::to_string(index) + "]";
}

bool CheckPositive(const std::string& path, double value, const char* unit, std::string* error) {
  if (!std::isfinite(value)) return Fail(error, path + ": must be a finite number" + Got(value));
  if (!(value > 0)) return Fail(error, path + ": must be > 0 [" + unit + "]" + Got(value));
  return true;
}

bool CheckNonNegative(const std::string& path, double value, std::string* error) {
  if (!std::isfinite(value)) return Fail(error, path + ": must be a finite number" + Got(value));
  if (value < 0) return Fail(error, path + ": must be >= 0 [m]" + Got(value));
  return true;
}

bool CheckBox(const BayBox& box, const std::string& path, std::string* error) {
  return CheckPositive(path + ".mass", box.mass, "kg", error) &&
         CheckPositive(path + ".height", box.height, "m", error);
}

std::string Span(double from, double to) {
  return "[" + validation::ComputedNumber(from) + ", " + validation::ComputedNumber(to) + "]";
}

// Cells and fixed obstacles are solid: none may overlap another (touching is fine, as between
// two stacks of a scenario).
bool CheckFootprints(const Bay& bay, std::string* error) {
  struct Footprint {
    double from, to;
    std::string path;
  };
  std::vector<Footprint> footprints;
  for (size_t i = 0; i < bay.ship.rows.size(); ++i) {
    const ShipRow& row = bay.ship.rows[i];
    footprints.push_back({row.x - 0.5 * row.width, row.x + 0.5 * row.width,
                          PlaceName({BayPlace::Kind::kRow, static_cast<int>(i)})});
  }
  const size_t row_count = footprints.size();
  for (size_t i = 0; i < bay.obstacles.size(); ++i) {
    footprints.push_back(
        {bay.obstacles[i].from, bay.obstacles[i].to, "obstacles[" + std::to_string(i) + "]"});
  }
  for (size_t i = 0; i < footprints.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const Footprint &a = footprints[i], &b = footprints[j];
      if (a.from < b.to && b.from < a.to) {
        const std::string what = i < row_count ? "its cell " : "";
        return Fail(error, a.path + ": " + what + Span(a.from, a.to) + " overlaps " + b.path +
                               " " + Span(b.from, b.to));
      }
    }
  }
  // A lane under the ship could not be reached by a truck; it is a typo.
  for (size_t j = 0; j < bay.lanes.size(); ++j) {
    for (size_t i = 0; i < row_count; ++i) {
      const Footprint& cell = footprints[i];
      const double x = bay.lanes[j].x;
      if (x > cell.from && x < cell.to) {
        return Fail(error, PlaceName({BayPlace::Kind::kLane, static_cast<int>(j)}) + ".x: " +
                               FormatNumber(x) + " lies in " + cell.path + "'s cell " +
                               Span(cell.from, cell.to));
      }
    }
  }
  return true;
}

bool CheckLanes(const Bay& bay, std::string* error) {
  if (bay.lanes.empty()) return Fail(error, "quay.lanes: at least one lane (got none)");
  const bool load = bay.sequence.kind == kLoadSequence;
  const bool discharge = bay.sequence.kind == kDischargeSequence;
  for (size_t j = 0; j < bay.lanes.size(); ++j) {
    const QuayLane& lane = bay.lanes[j];
    const std::string path = PlaceName({BayPlace::Kind::kLane, static_cast<int>(j)});
    if (!std::isfinite(lane.x)) return Fail(error, path + ".x: must be a finite number" + Got(lane.x));
    if (!CheckNonNegative(path + ".surface", lane.surface, error) ||
        !CheckPositive(path + ".width", lane.width, "m", error)) {
      return false;
    }
    if (discharge && !lane.boxes.empty()) {
      return Fail(error, path + ".boxes: only with \"sequence\": \"load\" or a list of moves "
                                "(a discharge takes its boxes from the ship)");
    }
    for (size_t k = 0; k < lane.boxes.size(); ++k) {
      const BayBox& box = lane.boxes[k];
      const std::string box_path = BoxPath(path, k);
      if (!CheckBox(box, box_path, error)) return false;
      if (load && box.row < 0) {
        return Fail(error, box_path + ".row: missing: with \"sequence\": \"load\" each lane's "
                                      "box names the ship row it is loaded onto");
      }
      if (load && box.row >= static_cast<int>(bay.ship.rows.size())) {
        return Fail(error, box_path + ".row: no such row (ship.rows has " +
                               std::to_string(bay.ship.rows.size()) + "; got " +
                               std::to_string(box.row) + ")");
      }
      if (!load && box.row >= 0) {
        return Fail(error, box_path + ".row: only with \"sequence\": \"load\"; a listed move "
                                      "names the row it goes to");
      }
    }
  }
  return true;
}

bool CheckSequence(const Bay& bay, std::string* error) {
  const std::string& kind = bay.sequence.kind;
  if (kind != kDischargeSequence && kind != kLoadSequence && kind != kExplicitSequence) {
    return Fail(error, "sequence: unknown sequence \"" + kind +
                           "\" (expected \"discharge\", \"load\" or a list of moves)");
  }
  if (kind != kExplicitSequence && !bay.sequence.moves.empty()) {
    return Fail(error, "sequence: moves are listed only for an explicit sequence");
  }
  for (size_t i = 0; i < bay.sequence.moves.size(); ++i) {
    const BayMove& move = bay.sequence.moves[i];
    const std::string path = "sequence[" + std::to_string(i) + "]";
    if (move.from.kind == move.to.kind) {
      return Fail(error, path + ": a move goes from a ship row to a quay lane or from a lane to "
                                "a row (got " + PlaceName(move.from) + " to " +
                                PlaceName(move.to) + ")");
    }
    const std::pair<const char*, BayPlace> ends[] = {{"from", move.from}, {"to", move.to}};
    for (const auto& [key, place] : ends) {
      const size_t count =
          place.kind == BayPlace::Kind::kRow ? bay.ship.rows.size() : bay.lanes.size();
      if (place.index < 0 || static_cast<size_t>(place.index) >= count) {
        return Fail(error, path + "." + key + ": no such " +
                               (place.kind == BayPlace::Kind::kRow ? "row" : "lane") + " (" +
                               std::to_string(count) + " given; got " +
                               std::to_string(place.index) + ")");
      }
    }
  }
  return true;
}

// Before anything walks the lists: a huge one is refused, not checked item by item.
bool CheckSizes(const Bay& bay, std::string* error) {
  const auto too_many = [error](const std::string& path, size_t count, int limit,
                                const char* real) {
    return Fail(error, path + ": at most " + std::to_string(limit) + " (" + real + "; got " +
                           std::to_string(count) + ")");
  };
  if (bay.ship.rows.size() > static_cast<size_t>(kMaxBayRows))
    return too_many("ship.rows", bay.ship.rows.size(), kMaxBayRows, "a mega-max ship has 25");
  if (bay.lanes.size() > static_cast<size_t>(kMaxBayLanes))
    return too_many("quay.lanes", bay.lanes.size(), kMaxBayLanes, "a crane serves a few");
  if (bay.obstacles.size() > static_cast<size_t>(kMaxStacks))
    return too_many("obstacles", bay.obstacles.size(), kMaxStacks, "the stacks of a scenario");
  if (bay.sequence.moves.size() > static_cast<size_t>(kMaxBayMoves))
    return too_many("sequence", bay.sequence.moves.size(), kMaxBayMoves, "twice the boxes");
  size_t boxes = 0;
  for (const ShipRow& row : bay.ship.rows) boxes += row.boxes.size();
  for (const QuayLane& lane : bay.lanes) boxes += lane.boxes.size();
  if (boxes > static_cast<size_t>(kMaxBayBoxes)) {
    return too_many("ship.rows and quay.lanes", boxes, kMaxBayBoxes,
                    "boxes in all; a mega-max bay holds about 600");
  }
  return true;
}

}  // namespace

bool BayFieldsAreValid(const Bay& bay, std::string* error) {
  if (!CheckSizes(bay, error)) return false;
  if (!CheckPositive("crane.trolley_mass", bay.crane.trolley_mass, "kg", error) ||
      !CheckPositive("crane.gravity", bay.crane.gravity, "m/s^2", error) ||
      !CheckPositive("rail_height", bay.rail_height, "m", error)) {
    return false;
  }
  if (bay.drives.storage.has_value()) {
    return Fail(error, "drives.storage: not in a bay file: its charge would carry from leg to "
                       "leg, which each leg's solve does not know");
  }
  const Spreader& spreader = bay.spreader;
  if (!CheckPositive("spreader.mass", spreader.mass, "kg", error) ||
      !CheckPositive("spreader.width", spreader.width, "m", error) ||
      (spreader.height && !CheckPositive("spreader.height", *spreader.height, "m", error)) ||
      (spreader.hoist_speed &&
       !CheckPositive("spreader.hoist_speed", *spreader.hoist_speed, "m/s", error))) {
    return false;
  }
  if (bay.ship.rows.empty()) return Fail(error, "ship.rows: at least one row (got none)");
  for (size_t i = 0; i < bay.ship.rows.size(); ++i) {
    const ShipRow& row = bay.ship.rows[i];
    const std::string path = PlaceName({BayPlace::Kind::kRow, static_cast<int>(i)});
    if (!std::isfinite(row.x)) return Fail(error, path + ".x: must be a finite number" + Got(row.x));
    if (!CheckNonNegative(path + ".base", row.base, error) ||
        !CheckPositive(path + ".width", row.width, "m", error)) {
      return false;
    }
    for (size_t k = 0; k < row.boxes.size(); ++k) {
      if (!CheckBox(row.boxes[k], BoxPath(path, k), error)) return false;
    }
  }
  if (bay.ship.hold &&
      !CheckPositive("ship.hold.cell_guide_top", bay.ship.hold->cell_guide_top, "m", error)) {
    return false;
  }
  for (size_t i = 0; i < bay.obstacles.size(); ++i) {
    const Stack& obstacle = bay.obstacles[i];
    const std::string path = "obstacles[" + std::to_string(i) + "]";
    if (!std::isfinite(obstacle.from) || !std::isfinite(obstacle.to)) {
      return Fail(error, path + ": from and to must be finite numbers");
    }
    if (!(obstacle.from < obstacle.to)) {
      return Fail(error, path + ".to: must be > from (got from = " + FormatNumber(obstacle.from) +
                             ", to = " + FormatNumber(obstacle.to) + ")");
    }
    if (!CheckNonNegative(path + ".height", obstacle.height, error)) return false;
  }
  return CheckSequence(bay, error) && CheckLanes(bay, error) && CheckFootprints(bay, error);
}

}  // namespace bay

bool BayIsValid(const Bay& bay, std::string* error) {
  std::vector<BayLeg> legs;
  return PlanLegs(bay, &legs, error);  // the bay's fields first, then every leg
}

}  // namespace stsopt
