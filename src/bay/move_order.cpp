// The order of a bay's moves (README, "Bay plans", the order rule).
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

// The row whose box goes next in a discharge: the highest top; among the tops within
// kTierTolerance of it the row nearest the quay, then the lower index. -1 when all are empty.
int NextDischargeRow(const Bay& bay, const Stowage& stowage) {
  double highest = 0.0;
  bool any = false;
  for (int row = 0; row < stowage.row_count(); ++row) {
    if (stowage.IsEmpty(row)) continue;
    highest = any ? std::max(highest, stowage.TopOf(row)) : stowage.TopOf(row);
    any = true;
  }
  if (!any) return -1;
  const double quay = QuayPosition(bay);
  int chosen = -1;
  for (int row = 0; row < stowage.row_count(); ++row) {
    if (stowage.IsEmpty(row) || stowage.TopOf(row) < highest - kTierTolerance) continue;
    if (chosen < 0 || std::abs(bay.ship.rows[row].x - quay) <
                          std::abs(bay.ship.rows[chosen].x - quay)) {
      chosen = row;
    }
  }
  return chosen;
}

// Every box of `stowage` in the discharge order: the row it leaves and the box.
std::vector<std::pair<int, StowedBox>> DischargeOrder(const Bay& bay, Stowage stowage) {
  std::vector<std::pair<int, StowedBox>> order;
  for (int row = NextDischargeRow(bay, stowage); row >= 0; row = NextDischargeRow(bay, stowage))
    order.emplace_back(row, stowage.Remove(row));
  return order;
}

// The k-th box discharged goes to lane k mod L.
std::vector<ResolvedMove> DischargeMoves(const Bay& bay) {
  std::vector<ResolvedMove> moves;
  for (const auto& [row, stowed] : DischargeOrder(bay, Stowage(bay.ship))) {
    const int lane = static_cast<int>(moves.size() % bay.lanes.size());
    moves.push_back(
        {{BayPlace::Kind::kRow, row}, {BayPlace::Kind::kLane, lane}, stowed.box, stowed.name});
  }
  return moves;
}

// The final stowage's discharge order, reversed: bottom-up on every row, each box from its own
// lane, the boxes aboard from the start left out.
std::vector<ResolvedMove> LoadMoves(const Bay& bay) {
  Stowage final_stowage(bay.ship);
  for (size_t j = 0; j < bay.lanes.size(); ++j) {
    const std::vector<BayBox>& boxes = bay.lanes[j].boxes;
    const BayPlace lane{BayPlace::Kind::kLane, static_cast<int>(j)};
    for (size_t k = 0; k < boxes.size(); ++k) {
      final_stowage.Add(boxes[k].row,
                        {boxes[k], PlaceName(lane) + ".boxes[" + std::to_string(k) + "]", lane});
    }
  }
  const auto discharge = DischargeOrder(bay, std::move(final_stowage));
  std::vector<ResolvedMove> moves;
  for (auto it = discharge.rbegin(); it != discharge.rend(); ++it) {
    const StowedBox& stowed = it->second;
    if (stowed.origin.kind != BayPlace::Kind::kLane) continue;
    moves.push_back({stowed.origin, {BayPlace::Kind::kRow, it->first}, stowed.box, stowed.name});
  }
  return moves;
}

bool ExplicitOrder(const Bay& bay, std::vector<ResolvedMove>* moves, std::string* error) {
  Stowage stowage(bay.ship);
  std::vector<size_t> taken(bay.lanes.size(), 0);  // per lane, the boxes already loaded
  for (size_t i = 0; i < bay.sequence.moves.size(); ++i) {
    const BayMove& move = bay.sequence.moves[i];
    const std::string path = "sequence[" + std::to_string(i) + "].from";
    if (move.from.kind == BayPlace::Kind::kRow) {
      if (stowage.IsEmpty(move.from.index)) {
        return Fail(error, path + ": " + PlaceName(move.from) + " has no box left to discharge");
      }
      const StowedBox box = stowage.Remove(move.from.index);
      moves->push_back({move.from, move.to, box.box, box.name});
    } else {
      const int lane = move.from.index;
      if (taken[lane] == bay.lanes[lane].boxes.size()) {
        return Fail(error, path + ": " + PlaceName(move.from) + " has no box left to load (" +
                               std::to_string(taken[lane]) + " given)");
      }
      const size_t k = taken[lane]++;
      const BayBox& box = bay.lanes[lane].boxes[k];
      const std::string name = PlaceName(move.from) + ".boxes[" + std::to_string(k) + "]";
      stowage.Add(move.to.index, {box, name, move.from});
      moves->push_back({move.from, move.to, box, name});
    }
  }
  return true;
}

}  // namespace

double QuayPosition(const Bay& bay) {
  double sum = 0.0;
  for (const QuayLane& lane : bay.lanes) sum += lane.x;
  return sum / static_cast<double>(bay.lanes.size());
}

}  // namespace bay

std::string PlaceName(const BayPlace& place) {
  return (place.kind == BayPlace::Kind::kRow ? "ship.rows[" : "quay.lanes[") +
         std::to_string(place.index) + "]";
}

const char* ToString(LegKind kind) { return kind == LegKind::kLaden ? "laden" : "empty"; }

bool ResolveMoves(const Bay& bay, std::vector<ResolvedMove>* moves, std::string* error) {
  if (!bay::BayFieldsAreValid(bay, error)) return false;
  std::vector<ResolvedMove> order;
  if (bay.sequence.kind == kDischargeSequence) {
    order = bay::DischargeMoves(bay);
  } else if (bay.sequence.kind == kLoadSequence) {
    order = bay::LoadMoves(bay);
  } else if (!bay::ExplicitOrder(bay, &order, error)) {
    return false;
  }
  if (order.empty()) {
    return validation::Fail(
        error, bay.sequence.kind == kLoadSequence
                   ? "quay.lanes: no box to load (every lane's boxes are empty)"
                   : bay.sequence.kind == kDischargeSequence
                         ? "ship.rows: no box to discharge (every row's boxes are empty)"
                         : "sequence: the list of moves is empty");
  }
  // The empty spreader has to travel between two moves: a move may not pick where the one
  // before it set down (that would be a vertical motion only).
  for (size_t m = 1; m < order.size(); ++m) {
    if (order[m].from == order[m - 1].to) {
      return validation::Fail(
          error, "sequence[" + std::to_string(m) + "].from: picks at " +
                     PlaceName(order[m].from) + ", where the move before it set down; the "
                     "empty leg between them would not travel");
    }
  }
  *moves = std::move(order);
  return true;
}

}  // namespace stsopt
