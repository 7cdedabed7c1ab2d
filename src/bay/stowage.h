// The boxes aboard while a bay is worked: what each leg's stack profile is made of.
#pragma once

#include <string>
#include <vector>

#include "stsopt/bay.h"

namespace stsopt::bay {

struct StowedBox {
  BayBox box;
  std::string name;  // "ship.rows[1].boxes[2]", "quay.lanes[0].boxes[1]"
  BayPlace origin;   // where it was when the file was read
};

class Stowage {
 public:
  // The ship's rows with the boxes the file puts aboard.
  explicit Stowage(const Ship& ship);

  int row_count() const { return static_cast<int>(rows_.size()); }
  bool IsEmpty(int row) const { return boxes_[row].empty(); }
  // [m] base plus the heights of the boxes aboard: where the next box is set down.
  double TopOf(int row) const;
  const StowedBox& Top(int row) const { return boxes_[row].back(); }
  StowedBox Remove(int row);
  void Add(int row, StowedBox box) { boxes_[row].push_back(std::move(box)); }

  // Each row as a stack over its cell [x - width / 2, x + width / 2], TopOf high; rows at
  // height 0 are the ground and left out.
  std::vector<Stack> RowStacks() const;

 private:
  std::vector<ShipRow> rows_;  // the geometry; their boxes are in boxes_
  std::vector<std::vector<StowedBox>> boxes_;
};

// The bay's own fields, before any leg is built (bay_validation.cpp).
bool BayFieldsAreValid(const Bay& bay, std::string* error);

// The quay's x for the order rule: the mean of the lanes' x.
double QuayPosition(const Bay& bay);

}  // namespace stsopt::bay
