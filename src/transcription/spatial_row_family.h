// A row family of the spatial phase, and what every one of them reads: the scenario, the
// stages' polynomials and the characteristic units its rows are scaled by.
#pragma once

#include "stsopt/scenario.h"
#include "transcription/characteristic_scales.h"
#include "transcription/row_family.h"
#include "transcription/spatial_stages.h"

namespace stsopt::transcription {

class SpatialRowFamily : public RowFamily {
 protected:
  // All three must outlive this object.
  SpatialRowFamily(const Scenario& scenario, const SpatialStages& stages,
                   const CharacteristicScales& units)
      : scenario_(scenario), stages_(stages), units_(units) {}

  const Scenario& scenario_;
  const SpatialStages& stages_;
  const CharacteristicScales& units_;
};

}  // namespace stsopt::transcription
