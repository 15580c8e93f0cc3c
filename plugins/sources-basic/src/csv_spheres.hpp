#pragma once
#include <string>
#include <vector>

#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::sources {

/// Spheres from a CSV file with named columns (schemas/source/csv.schema.json).
class CsvSpheres final : public ParticleSource {
 public:
  /// Reads and checks the whole file now, so that a bad file is refused before the run.
  explicit CsvSpheres(Parameters& params);
  void insert(SimulationState& state) override;

 private:
  std::string material_;
  std::vector<ParticleSeed> seeds_;
};

}  // namespace quicksand::sources
