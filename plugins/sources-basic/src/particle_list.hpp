#pragma once
#include <string>
#include <vector>

#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::sources {

/// Spheres given one by one (schemas/source/list.schema.json).
class ParticleList final : public ParticleSource {
 public:
  explicit ParticleList(Parameters& params);
  void insert(SimulationState& state) override;
  double count() const override { return static_cast<double>(entries_.size()); }

 private:
  struct Entry {
    ParticleSeed seed;
    std::string material;
    bool frozen = false;  // held fixed
  };
  std::vector<Entry> entries_;
};

}  // namespace quicksand::sources
