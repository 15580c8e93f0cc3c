#pragma once
#include <string>

#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::sources {

/// Spheres from a LAMMPS data file, Atoms lines "id type diameter density x y z" and, if the
/// file has one, a Velocities section "id vx vy vz wx wy wz" (schemas/source/lammps_data.schema.json).
class LammpsData final : public ParticleSource {
 public:
  /// Reads and checks the whole file now, so that a bad file is refused before the run (file:line
  /// and the value): numbers that are not wholly finite numbers, diameters and densities that
  /// are not positive, duplicate ids. insert() refuses spheres outside the domain or behind a
  /// wall, coincident centres and large overlaps (particle_file.hpp).
  explicit LammpsData(Parameters& params);
  void insert(SimulationState& state) override;

 private:
  struct Atom {
    long long id;
    std::size_t line;  // in the file
    double diameter, density, x, y, z;
    double v[3] = {0, 0, 0}, w[3] = {0, 0, 0};  // from a Velocities section, if any
  };
  void read_velocities(std::istream& in, std::size_t line_no);  // line_no: lines read so far
  std::string material_;
  std::string file_;
  std::vector<Atom> atoms_;
};

}  // namespace quicksand::sources
