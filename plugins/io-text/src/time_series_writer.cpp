#include "time_series_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "quicksand/dem/contact_graph.hpp"
#include "quicksand/state/particle_measures.hpp"

namespace quicksand::io {

namespace {
struct Scalars {
  std::size_t particles = 0, contacts = 0, wall_contacts = 0;
  double kinetic = 0, rotational = 0, max_overlap = 0;
};

Scalars measure(const SimulationState& state) {
  const auto& p = state.particles;
  Scalars s;
  const KineticEnergy e = kinetic_energy(p);
  s.particles = e.particles;
  s.kinetic = e.translational;
  s.rotational = e.rotational;
  s.contacts = dem::touching_contacts(state).size();  // between free particles, as probe.coordination
  if (state.pairs) {  // the largest overlap of any pair, plate members included (a blow-up warning)
    const auto& pairs = *state.pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const std::size_t i = pairs.i[k], j = pairs.j[k];
      const double reach = p.radius[i] + p.radius[j];
      const double d = std::sqrt(std::pow(p.x[j] - p.x[i], 2) + std::pow(p.y[j] - p.y[i], 2) + std::pow(p.z[j] - p.z[i], 2));
      if (d < reach) s.max_overlap = std::max(s.max_overlap, (reach - d) / reach);
    }
  }
  if (state.wall_pairs)
    for (double f : state.wall_pairs->normal_force) s.wall_contacts += f > 0;
  return s;
}
}  // namespace

TimeSeriesWriter::TimeSeriesWriter(Parameters& params) : file_(params.string("file")) {}

void TimeSeriesWriter::initialize(const SimulationState& state, const RunContext& run) {
  std::string header =
      "time_s,particles,kinetic_translational_J,kinetic_rotational_J,contacts,wall_contacts,max_overlap_over_d,gravity_z_m_s2";
  for (const auto& plate : state.plates) header += fmt::format(",{0}_dz_m,{0}_vx_m_s,{0}_vz_m_s,{0}_fx_N,{0}_fz_N", plate.name);
  out_ = &run.files->series(file_, header);
}

void TimeSeriesWriter::write(const SimulationState& state) {
  const Scalars s = measure(state);
  *out_ << fmt::format("{:.9e},{},{:.9e},{:.9e},{},{},{:.6e},{:.6g}", state.step.time, s.particles, s.kinetic, s.rotational,
                      s.contacts, s.wall_contacts, s.max_overlap, state.gravity[2]);
  for (const auto& plate : state.plates)
    *out_ << fmt::format(",{:.12e},{:.9e},{:.9e},{:.9e},{:.9e}", plate.displacement[2], plate.velocity[0], plate.velocity[2],
                        plate.contact_force[0], plate.contact_force[2]);
  *out_ << "\n";
}

}  // namespace quicksand::io
