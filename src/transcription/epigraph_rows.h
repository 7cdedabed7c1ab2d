// The epigraph rows z >= e / eta_m and z >= eta_r e, i.e. z >= the drive's grid power, for each
// drive at a point of an interval, with e its converter power (the paper's P when the drive is
// lossless, model/drive_losses.h): they make the regenerating energy smooth (paper section 3).
// The power limits sit on the mechanical outputs P_T, P_H of the same term
// (drive_limit_rows.h), so they join it.
#pragma once

#include <memory>

#include "transcription/point_function.h"
#include "transcription/phase_stages.h"

namespace stsopt::transcription {

class EpigraphRows final : public PhaseRowFamily {
 public:
  EpigraphRows(const Scenario& scenario, const PhaseStages& stages,
               const CharacteristicScales& units);
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  std::unique_ptr<PointFunction> powers_;
};

}  // namespace stsopt::transcription
