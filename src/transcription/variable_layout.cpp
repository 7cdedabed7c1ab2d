#include "transcription/variable_layout.h"

namespace stsopt::transcription {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;

VariableLayout::VariableLayout(int intervals, int degree, int aux_degree)
    : intervals_(intervals), degree_(degree), aux_degree_(aux_degree) {
  // Per interval: inputs, z_T and z_H coefficients, then the states of nodes 1..d.
  block_ = kNumInputs + kNumDrives * (aux_degree + 1) + degree * kNumSpatialStates;
  size_ = kNumSpatialStates + intervals * block_;
}

int VariableLayout::state(int node, int component) const {
  if (node == 0) return component;
  const int interval = (node - 1) / degree_;
  const int r = node - interval * degree_;  // 1..d
  return block_start(interval) + kNumInputs + kNumDrives * aux_size() +
         (r - 1) * kNumSpatialStates + component;
}

int VariableLayout::input(int interval, int which) const { return block_start(interval) + which; }

int VariableLayout::aux(int interval, int drive, int coefficient) const {
  return block_start(interval) + kNumInputs + drive * aux_size() + coefficient;
}

}  // namespace stsopt::transcription
