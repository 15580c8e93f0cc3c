#include "fluid_profiles_writer.hpp"

#include <fmt/format.h>

#include "quicksand/errors.hpp"
#include "quicksand/fluid/fluid_measures.hpp"

namespace quicksand::io {

FluidProfilesWriter::FluidProfilesWriter(Parameters& params) : file_(params.string("file")) {}

void FluidProfilesWriter::check(const SimulationState& state) const {
  if (!state.fluid.active)
    throw ParameterError({"", "writer.fluid_profiles needs a fluid, and the case has none", {"select a /fluid solver and a /grid"}});
}

void FluidProfilesWriter::initialize(const SimulationState&, const RunContext& run) {
  out_ = &run.files->series(file_, "time_s,layer,z_m,pressure_Pa,porosity,permeability_m2,solid_vz_m_s,fluid_vz_m_s,darcy_vz_m_s");
}

void FluidProfilesWriter::write(const SimulationState& state) {
  const FluidGrid& g = state.fluid;
  const std::size_t layer = g.cells[0] * g.cells[1];
  for (std::size_t iz = 0; iz < g.cells[2]; ++iz) {
    double p = 0, n = 0, k = 0, vs = 0, vf = 0, q = 0;
    for (std::size_t c = iz * layer; c < (iz + 1) * layer; ++c) {
      p += g.pressure[c], n += g.porosity(c), k += g.permeability[c], vs += g.solid_vz[c], vf += g.fluid_vz[c];
      q += darcy_velocity_z(g, c);
    }
    const double m = 1.0 / static_cast<double>(layer);
    *out_ << fmt::format("{:.9g},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", state.step.time, iz,
                        g.z_bottom + (static_cast<double>(iz) + 0.5) * g.dz(), p * m, n * m, k * m, vs * m, vf * m, q * m);
  }
}

}  // namespace quicksand::io
