// Where each unknown of the spatial collocation NLP lives in the NLP vector.
#pragma once

#include "model/crane_model.h"

namespace stsopt::transcription {

// Ordered interval by interval, so that the KKT matrix is banded: the states of node 0, then per
// interval its inputs, its z_T and z_H coefficients and the states of its nodes 1..d (node d is
// the next interval's node 0).
class VariableLayout {
 public:
  VariableLayout(int intervals, int degree, int aux_degree);
  int intervals() const { return intervals_; }
  int degree() const { return degree_; }
  int aux_size() const { return aux_degree_ + 1; }
  int num_nodes() const { return intervals_ * degree_ + 1; }
  int size() const { return size_; }
  // State node r (0..d) of interval k is global node k d + r.
  int node(int interval, int r) const { return interval * degree_ + r; }
  int state(int node, int component) const;
  int input(int interval, int which) const;
  int aux(int interval, int drive, int coefficient) const;

 private:
  int block_start(int interval) const { return model::kNumSpatialStates + interval * block_; }
  int intervals_, degree_, aux_degree_, block_, size_;
};

}  // namespace stsopt::transcription
