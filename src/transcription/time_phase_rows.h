// The rows only a time phase has (time_stages.h): its collocation defects in t, the rows that
// keep its intervals equally long, its interpolated state bounds, and the continuity rows that
// join consecutive phases. The epigraph, drive limit and power rows are the spatial phase's
// (PhaseRowFamily), at the same points.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "transcription/phase_stages.h"
#include "transcription/point_function.h"
#include "transcription/time_stages.h"

namespace stsopt::transcription {

// The bounds of time-phase state `component` inside `window` (its depth bound and x_p range).
void TimeStateBounds(const Limits& limits, const TimeWindow& window, int component,
                     double* lower, double* upper);

// Force, duration and node state bounds of the phase into lower and upper (sized to the NLP).
void SetTimeNodeBounds(const Scenario& scenario, const TimeStages& stages,
                       std::vector<double>* lower, std::vector<double>* upper);

// ds/dtau - h f(s, u, z) = 0 for every state of the phase (x_p too: dx_p/dt = dx_p) at a
// collocation point, f the time-domain model (paper eq. 1) with the energies' rates z.
class TimeCollocationDefects final : public RowFamily {
 public:
  TimeCollocationDefects(const Scenario& scenario, const TimeStages& stages,
                         const CharacteristicScales& units);
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  const TimeStages& stages_;
  const CharacteristicScales& units_;
  std::unique_ptr<PointFunction> rate_;
};

// h_k - h_k+1 = 0: one free duration for the phase, shared so that every row couples only
// neighbouring stages (nlp::StageStructure).
class EqualDurationRows final : public RowFamily {
 public:
  EqualDurationRows(const TimeStages& stages, const CharacteristicScales& units)
      : stages_(stages), units_(units) {}
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  const TimeStages& stages_;
  const CharacteristicScales& units_;
};

// The state bounds at an interpolated point (the last Gauss point for d >= 2), as rows where
// the node bounds do not imply them.
class TimeBoundRows final : public RowFamily {
 public:
  TimeBoundRows(const Scenario& scenario, const TimeStages& stages,
                const CharacteristicScales& units, const std::vector<double>& variable_lower,
                const std::vector<double>& variable_upper)
      : scenario_(scenario), stages_(stages), units_(units), lower_(variable_lower),
        upper_(variable_upper) {}
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  const Scenario& scenario_;
  const TimeStages& stages_;
  const CharacteristicScales& units_;
  const std::vector<double>& lower_;
  const std::vector<double>& upper_;
};

// Continuity of every spatial state (t, speeds, depth, rope, sway, energies) from node
// `from_node` of one phase to node `to_node` of the next: x_p itself is fixed on both sides.
void AddJunctionRows(const VariableLayout& from, int from_node, const VariableLayout& to,
                     int to_node, const CharacteristicScales& units, TermAssembly* rows);

}  // namespace stsopt::transcription
