#pragma once
#include <array>
#include <string>

#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::sources {

/// Equal spheres on a simple cubic lattice (schemas/source/lattice.schema.json).
class Lattice final : public ParticleSource {
 public:
  /// Reads the parameters; refuses a spacing smaller than the diameter (overlapping spheres).
  explicit Lattice(Parameters& params);
  void insert(SimulationState& state) override;
  double count() const override;

 private:
  std::string material_;
  double diameter_;                  // m
  std::array<long long, 3> counts_;  // sites along x, y, z
  double spacing_;                   // m
  std::array<double, 3> lower_;      // m
  std::array<double, 3> velocity_;   // m/s
  bool frozen_;                      // held fixed
};

}  // namespace quicksand::sources
