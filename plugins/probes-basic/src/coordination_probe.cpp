#include "coordination_probe.hpp"

#include <fmt/format.h>

#include "quicksand/dem/contact_graph.hpp"
#include "quicksand/state/particle_measures.hpp"

namespace quicksand::probes {

CoordinationProbe::CoordinationProbe(Parameters& params)
    : thornton_(params.string("rattlers") == "thornton"),
      min_contacts_(static_cast<std::size_t>(params.integer("min_contacts"))),
      file_name_(params.string("file")) {
  if (params.has("region")) {
    Parameters region = params.object("region");
    const auto lo = region.numbers("lower", 3), hi = region.numbers("upper", 3);
    region_ = Box{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
  }
}

void CoordinationProbe::initialize(const SimulationState&, const RunContext& run) {
  out_ = &run.files->series(file_name_, std::string("time_s,particles,contacts,Z,Z_m,rattlers") +
                                             (region_ ? ",region_particles,region_Z" : ""));
}

void CoordinationProbe::sample(const SimulationState& state) {
  const auto& p = state.particles;
  // Vertices: the free local particles, renumbered.
  std::vector<std::uint32_t> vertex(p.size(), UINT32_MAX);
  std::uint32_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.motion[i] == ParticleMotion::free) vertex[i] = n++;
  auto edges = dem::touching_contacts(state);
  std::vector<std::size_t> count(p.size(), 0);
  for (auto& [a, b] : edges) {
    ++count[a], ++count[b];
    a = vertex[a], b = vertex[b];
  }
  const Coordination c = thornton_ ? coordination_thornton(n, edges) : coordination_iterative(n, edges, min_contacts_);
  *out_ << fmt::format("{:.9e},{},{},{:.6f},{:.6f},{}", state.step.time, n, c.contacts, c.z, c.z_mechanical, c.rattlers);
  if (region_) {
    std::size_t inside = 0, sum = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.motion[i] == ParticleMotion::free && centre_inside(p, i, state.domain.box, region_->lower, region_->upper))
        ++inside, sum += count[i];
    }
    *out_ << fmt::format(",{},{:.6f}", inside, inside ? static_cast<double>(sum) / static_cast<double>(inside) : 0.0);
  }
  *out_ << "\n";
}

void CoordinationProbe::finalize() { out_ = nullptr; }

}  // namespace quicksand::probes
