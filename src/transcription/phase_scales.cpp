#include "transcription/phase_scales.h"

namespace stsopt::transcription {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;

namespace {

// Interval k's inputs and epigraph values, the same in every phase.
void SetIntervalScales(const VariableLayout& layout, int k, const CharacteristicScales& units,
                       std::vector<double>* scales) {
  for (int i = 0; i < kNumInputs; ++i) (*scales)[layout.input(k, i)] = units.Input(i);
  for (int d = 0; d < kNumDrives; ++d)
    for (int m = 0; m < layout.aux_size(); ++m) (*scales)[layout.aux(k, d, m)] = units.Power(d);
}

}  // namespace

double TimeStateScale(const CharacteristicScales& units, int component) {
  return component == kTimePosition ? units.length : units.State(component);
}

void SetSpatialPhaseScales(const SpatialStages& stages, const CharacteristicScales& units,
                           std::vector<double>* scales) {
  const VariableLayout& layout = stages.layout();
  std::vector<double>& s = *scales;
  for (int node = 0; node < layout.num_nodes(); ++node)
    for (int i = 0; i < kNumSpatialStates; ++i) s[layout.state(node, i)] = units.State(i);
  for (int k = 0; k < layout.intervals(); ++k) SetIntervalScales(layout, k, units, scales);
}

void SetTimePhaseScales(const TimeStages& stages, const CharacteristicScales& units,
                        std::vector<double>* scales) {
  const VariableLayout& layout = stages.layout();
  std::vector<double>& s = *scales;
  for (int node = 0; node < layout.num_nodes(); ++node)
    for (int i = 0; i < kNumTimePhaseStates; ++i)
      s[layout.state(node, i)] = TimeStateScale(units, i);
  for (int k = 0; k < layout.intervals(); ++k) {
    // The guess's own interval (0.04 s on paper) took more iterations (228 against 208).
    s[layout.duration(k)] = units.time / layout.intervals();
    SetIntervalScales(layout, k, units, scales);
  }
}

}  // namespace stsopt::transcription
