#pragma once
#include <string>
#include <vector>

#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::sources {

/// Spheres from a CSV file with named columns (schemas/source/csv.schema.json).
class CsvSpheres final : public ParticleSource {
 public:
  /// Reads and checks the whole file now, so that a bad file is refused before the run (file:line
  /// and the value): cells that are not wholly finite numbers, diameters that are not positive,
  /// a repeated value in an `id` column if there is one. insert() refuses spheres outside the
  /// domain or behind a wall, coincident centres and large overlaps (particle_file.hpp).
  explicit CsvSpheres(Parameters& params);
  void insert(SimulationState& state) override;

 private:
  struct Row {
    ParticleSeed seed;
    std::size_t line;  // in the file
  };
  std::string material_;
  std::string file_;
  std::vector<Row> rows_;
};

}  // namespace quicksand::sources
