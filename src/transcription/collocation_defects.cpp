#include "transcription/collocation_defects.h"

#include "transcription/model_functions.h"

namespace stsopt::transcription {

using model::kNumDrives;
using model::kNumInputs;
using model::kNumSpatialStates;

CollocationDefects::CollocationDefects(const Scenario& scenario, const SpatialStages& stages,
                                       const CharacteristicScales& units)
    : SpatialRowFamily(scenario, stages, units),
      left_side_(MakePointFunction(LeftSideFunction{})),
      right_side_(MakePointFunction(RightSideFunction{scenario.crane})) {}

void CollocationDefects::AddRows(int interval, double tau, TermAssembly* assembly) {
  const double h = stages_.length(interval);
  std::vector<std::vector<std::pair<int, double>>> rows(kNumSpatialStates);
  for (int i = 0; i < kNumSpatialStates; ++i)
    rows[i] = {{assembly->AddRow(0.0, 0.0, units_.CollocationRow(i)), 1.0}};

  Term left;
  left.function = left_side_.get();
  left.inputs.push_back(stages_.StateCombination(interval, tau, model::kSpatialSpeed));
  for (int i = 0; i < kNumSpatialStates; ++i)
    left.inputs.push_back(stages_.SlopeCombination(interval, tau, i));
  left.rows = rows;
  for (auto& output : left.rows) output[0].second = h;

  Term right;
  right.function = right_side_.get();
  for (int i = 0; i < kNumSpatialStates; ++i)
    right.inputs.push_back(stages_.StateCombination(interval, tau, i));
  for (int i = 0; i < kNumInputs; ++i) right.inputs.push_back(stages_.InputCombination(interval, i));
  for (int d = 0; d < kNumDrives; ++d)
    right.inputs.push_back(stages_.AuxCombination(interval, tau, d));
  right.rows = rows;
  for (auto& output : right.rows) output[0].second = -h;

  assembly->AddTerm(std::move(left));
  assembly->AddTerm(std::move(right));
}

}  // namespace stsopt::transcription
