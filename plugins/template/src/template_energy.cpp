#include "template_energy.hpp"

#include <fmt/format.h>

namespace template_plugin {

Energy energy_of(const quicksand::SimulationState& state) {
  const auto& p = state.particles;
  const auto& g = state.gravity;
  Energy e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.motion[i] != quicksand::ParticleMotion::free) continue;
    const double m = p.mass[i];
    e.kinetic_translational += 0.5 * m * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    e.kinetic_rotational += 0.5 * p.inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    e.potential -= m * (g[0] * p.x[i] + g[1] * p.y[i] + g[2] * p.z[i]);
  }
  return e;
}

TemplateEnergy::TemplateEnergy(quicksand::Parameters& params) : file_name_(params.string("file")) {}

void TemplateEnergy::initialize(const quicksand::SimulationState&, const quicksand::RunContext& run) {
  out_ = &run.files->series(file_name_, "time_s,kinetic_translational_J,kinetic_rotational_J,potential_J,total_J");
}

void TemplateEnergy::sample(const quicksand::SimulationState& state) {
  const Energy e = energy_of(state);
  *out_ << fmt::format("{:.9e},{:.17e},{:.17e},{:.17e},{:.17e}\n", state.step.time, e.kinetic_translational,
                      e.kinetic_rotational, e.potential, e.total());
}

void TemplateEnergy::finalize() { out_ = nullptr; }

}  // namespace template_plugin
