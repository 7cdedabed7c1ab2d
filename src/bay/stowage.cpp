#include "bay/stowage.h"

#include <utility>

namespace stsopt::bay {

Stowage::Stowage(const Ship& ship) : rows_(ship.rows), boxes_(ship.rows.size()) {
  for (size_t row = 0; row < rows_.size(); ++row) {
    const std::vector<BayBox>& boxes = rows_[row].boxes;
    for (size_t k = 0; k < boxes.size(); ++k) {
      boxes_[row].push_back({boxes[k],
                             PlaceName({BayPlace::Kind::kRow, static_cast<int>(row)}) +
                                 ".boxes[" + std::to_string(k) + "]",
                             {BayPlace::Kind::kRow, static_cast<int>(row)}});
    }
    rows_[row].boxes.clear();
  }
}

double Stowage::TopOf(int row) const {
  double top = rows_[row].base;
  for (const StowedBox& stowed : boxes_[row]) top += stowed.box.height;
  return top;
}

StowedBox Stowage::Remove(int row) {
  StowedBox top = std::move(boxes_[row].back());
  boxes_[row].pop_back();
  return top;
}

std::vector<Stack> Stowage::RowStacks() const {
  std::vector<Stack> stacks;
  for (int row = 0; row < row_count(); ++row) {
    const double height = TopOf(row);
    if (height <= 0.0) continue;
    const double half_width = 0.5 * rows_[row].width;
    stacks.push_back({rows_[row].x - half_width, rows_[row].x + half_width, height});
  }
  return stacks;
}

}  // namespace stsopt::bay
