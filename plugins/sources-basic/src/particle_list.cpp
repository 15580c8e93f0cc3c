#include "particle_list.hpp"

namespace quicksand::sources {

ParticleList::ParticleList(Parameters& params) {
  const auto& list = params.raw("particles");
  for (const auto& item : list) {
    Entry e;
    const auto position = item.at("position").get<std::vector<double>>();
    const auto velocity = item.at("velocity").get<std::vector<double>>();
    const auto spin = item.at("angular_velocity").get<std::vector<double>>();
    for (int k = 0; k < 3; ++k) {
      e.seed.position[k] = position[k];
      e.seed.velocity[k] = velocity[k];
      e.seed.angular_velocity[k] = spin[k];
    }
    e.seed.radius = 0.5 * item.at("diameter").get<double>();
    e.material = item.at("material").get<std::string>();
    entries_.push_back(e);
  }
}

void ParticleList::insert(SimulationState& state) {
  for (auto e : entries_) {
    e.seed.material = state.materials.index_of(e.material).value();
    state.particles.add(e.seed, state.materials[e.seed.material].density);
  }
}

}  // namespace quicksand::sources
