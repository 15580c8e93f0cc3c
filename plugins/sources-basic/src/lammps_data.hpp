#pragma once
#include <string>

#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::sources {

/// Spheres from a LAMMPS data file, Atoms lines "id type diameter density x y z"
/// (schemas/source/lammps_data.schema.json).
class LammpsData final : public ParticleSource {
 public:
  /// Reads and checks the whole file now, so that a bad file is refused before the run.
  explicit LammpsData(Parameters& params);
  void insert(SimulationState& state) override;

 private:
  struct Atom {
    long long id;
    double diameter, density, x, y, z;
  };
  std::string material_;
  std::vector<Atom> atoms_;
};

}  // namespace quicksand::sources
