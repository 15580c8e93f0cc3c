#include "lattice.hpp"

#include <fmt/format.h>

#include "quicksand/errors.hpp"

namespace quicksand::sources {

Lattice::Lattice(Parameters& params)
    : material_(params.string("material")),
      diameter_(params.number("diameter")),
      spacing_(params.has("spacing") ? params.number("spacing") : diameter_),
      frozen_(params.boolean("frozen")) {
  const auto counts = params.raw("counts").get<std::array<long long, 3>>();
  counts_ = counts;
  const auto lower = params.numbers("lower", 3);
  const auto velocity = params.numbers("velocity", 3);
  for (int k = 0; k < 3; ++k) {
    lower_[k] = lower[k];
    velocity_[k] = velocity[k];
  }
  if (spacing_ < diameter_)
    throw ParameterError({"/spacing", fmt::format("spacing {} m is smaller than the diameter {} m", spacing_, diameter_),
                          {"the spheres would overlap: use a spacing of at least the diameter"}});
}

double Lattice::count() const {
  return static_cast<double>(counts_[0]) * static_cast<double>(counts_[1]) * static_cast<double>(counts_[2]);
}

void Lattice::insert(SimulationState& state) {
  const std::int32_t material = state.materials.index_of(material_).value();
  const double density = state.materials[material].density;
  auto& p = state.particles;
  p.reserve(p.size() + static_cast<std::size_t>(counts_[0] * counts_[1] * counts_[2]));
  ParticleSeed seed;
  seed.radius = 0.5 * diameter_;
  seed.material = material;
  for (int k = 0; k < 3; ++k) seed.velocity[k] = velocity_[k];
  for (long long iz = 0; iz < counts_[2]; ++iz)
    for (long long iy = 0; iy < counts_[1]; ++iy)
      for (long long ix = 0; ix < counts_[0]; ++ix) {
        const long long index[3] = {ix, iy, iz};
        for (int k = 0; k < 3; ++k)
          seed.position[k] = lower_[k] + (static_cast<double>(index[k]) + 0.5) * spacing_;
        p.add(seed, density);
        if (frozen_) p.motion[p.size() - 1] = ParticleMotion::frozen;
      }
}

}  // namespace quicksand::sources
