#include "quicksand/loop/particle_stop_events.hpp"

#include <fmt/format.h>

#include <cmath>

#include "quicksand/errors.hpp"

namespace quicksand {

ParticleStopEvents::ParticleStopEvents(const RunSettings& settings)
    : contacts_tag_(settings.stop_contacts_ended_tag),
      speed_tag_(settings.stop_speed_tag),
      below_(settings.stop_speed_below),
      above_(settings.stop_speed_above) {}

void ParticleStopEvents::check(const ParticleArrays& p) const {
  auto refuse_missing = [&](const std::optional<std::uint64_t>& tag, const char* pointer) {
    if (!tag) return;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.tag[i] == *tag) return;
    throw ParameterError({pointer,
                          fmt::format("no particle has tag {}", *tag),
                          {fmt::format("tags run from 0 to {} in the order of insertion",
                                       p.size() ? p.size() - 1 : 0)}});
  };
  refuse_missing(contacts_tag_, "/run/stop/contacts_ended/tag");
  refuse_missing(speed_tag_, "/run/stop/particle_speed/tag");
  if (speed_tag_ && !below_ && !above_)
    throw ParameterError({"/run/stop/particle_speed",
                          "neither 'below' nor 'above' is set",
                          {"set one of them, in m/s"}});
}

std::size_t ParticleStopEvents::index_of(const ParticleArrays& p, std::uint64_t tag) {
  if (hint_ < p.size() && p.tag[hint_] == tag) return hint_;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.tag[i] == tag) return hint_ = i;
  return p.size();  // check() ensured it exists: not reached
}

bool ParticleStopEvents::touches(const SimulationState& state, std::size_t i) const {
  const auto& p = state.particles;
  auto local = [&](std::size_t k) {
    return k < p.size() ? k : static_cast<std::size_t>(p.owner[k - p.size()]);
  };
  if (state.pairs) {
    const auto& pairs = *state.pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if ((local(pairs.i[k]) == i || local(pairs.j[k]) == i) &&
          (pairs.normal_force[k] > 0 || pairs.tangential_force[k] > 0))
        return true;
  }
  if (state.wall_pairs) {
    const auto& walls = *state.wall_pairs;
    for (std::size_t k = 0; k < walls.size(); ++k)
      if (walls.particle[k] == i && (walls.normal_force[k] > 0 || walls.tangential_force[k] > 0))
        return true;
  }
  return false;
}

void ParticleStopEvents::observe(const SimulationState& state) {
  if (!contacts_tag_) return;
  touching_ = touches(state, index_of(state.particles, *contacts_tag_));
  touched_ = touched_ || touching_;
}

std::string ParticleStopEvents::reason(const SimulationState& state) {
  if (contacts_tag_ && touched_ && !touching_) return "contacts ended";
  if (speed_tag_) {
    const auto& p = state.particles;
    const std::size_t i = index_of(p, *speed_tag_);
    const double speed = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    if (below_ && speed < *below_) return "particle speed below";
    if (above_ && speed > *above_) return "particle speed above";
  }
  return "";
}

void ParticleStopEvents::save(io::BinaryWriter& out) const {
  out.value<std::uint8_t>(touched_ ? 1 : 0);
  out.value<std::uint8_t>(touching_ ? 1 : 0);
}

void ParticleStopEvents::restore(io::BinaryReader& in) {
  touched_ = in.value<std::uint8_t>() != 0;
  touching_ = in.value<std::uint8_t>() != 0;
}

}  // namespace quicksand
