#pragma once
#include <string>

#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::sources {

/// Spheres from a LAMMPS data file, Atoms lines "id type diameter density x y z" and, if the
/// file has one, a Velocities section "id vx vy vz wx wy wz" (schemas/source/lammps_data.schema.json).
class LammpsData final : public ParticleSource {
 public:
  /// Reads and checks the whole file now, so that a bad file is refused before the run.
  explicit LammpsData(Parameters& params);
  void insert(SimulationState& state) override;

 private:
  struct Atom {
    long long id;
    double diameter, density, x, y, z;
    double v[3] = {0, 0, 0}, w[3] = {0, 0, 0};  // from a Velocities section, if any
  };
  void read_velocities(std::istream& in, const std::string& file);
  std::string material_;
  std::vector<Atom> atoms_;
};

}  // namespace quicksand::sources
