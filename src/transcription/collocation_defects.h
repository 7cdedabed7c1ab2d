// The dynamics rows: h (dx_p ds/dx_p - f(s, u, z)) = 0 for every spatial state at a collocation
// point (paper section 3), scaled by the interval length h so that their gradients stay of order
// one as the grid is refined.
#pragma once

#include <memory>

#include "transcription/point_function.h"
#include "transcription/spatial_row_family.h"

namespace stsopt::transcription {

class CollocationDefects final : public SpatialRowFamily {
 public:
  CollocationDefects(const Scenario& scenario, const SpatialStages& stages,
                     const CharacteristicScales& units);
  void AddRows(int interval, double tau, TermAssembly* rows) override;

 private:
  std::unique_ptr<PointFunction> left_side_, right_side_;
};

}  // namespace stsopt::transcription
