#include "particle_list.hpp"

#include <fmt/format.h>

#include "quicksand/errors.hpp"

namespace quicksand::sources {

namespace {
bool moves(const ParticleSeed& seed) {
  for (int k = 0; k < 3; ++k)
    if (seed.velocity[k] != 0 || seed.angular_velocity[k] != 0) return true;
  return false;
}
}  // namespace

ParticleList::ParticleList(Parameters& params) {
  const auto& list = params.raw("particles");
  for (const auto& item : list) {
    Entry e;
    e.frozen = item.at("frozen").get<bool>();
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
    if (e.frozen && moves(e.seed))
      throw ParameterError({fmt::format("/particles/{}", entries_.size()), "a frozen particle is given a velocity",
                            {"a frozen particle never moves: remove its velocity and angular_velocity, or 'frozen'"}});
    entries_.push_back(e);
  }
}

void ParticleList::insert(SimulationState& state) {
  for (auto e : entries_) {
    e.seed.material = state.materials.index_of(e.material).value();
    state.particles.add(e.seed, state.materials[e.seed.material].density);
    if (e.frozen) state.particles.motion[state.particles.size() - 1] = ParticleMotion::frozen;
  }
}

}  // namespace quicksand::sources
