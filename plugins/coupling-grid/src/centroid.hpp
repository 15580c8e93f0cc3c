#pragma once
#include "quicksand/parameters.hpp"
#include "volume_coupling.hpp"

namespace quicksand::coupling {

/// Particle-centroid method: each particle's whole volume in the cell of its centre, and the
/// cell's fields at the particle (schemas/coupling/centroid.schema.json). The classic PCM of
/// unresolved CFD-DEM (e.g. Tsuji et al. 1993; CFDEM's "centre" locate model).
class Centroid final : public VolumeCoupling {
 public:
  explicit Centroid(Parameters&) {}

 protected:
  AxisWeights weights_along(const Axis& axis, int, double x, double) const override { return centroid_weights(axis, x); }
};

}  // namespace quicksand::coupling
