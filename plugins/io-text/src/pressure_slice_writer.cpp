#include "pressure_slice_writer.hpp"

#include <fmt/format.h>

#include "quicksand/errors.hpp"

namespace quicksand::io {

PressureSliceWriter::PressureSliceWriter(Parameters& params)
    : material_(params.string("material")),
      file_(params.string("file")),
      kind_(params.string("slice") == "middle" ? SliceKind::middle : SliceKind::mean) {}

double PressureSliceWriter::modulus(const SimulationState& state) const {
  const auto index = state.materials.index_of(material_);
  if (!index) throw ParameterError({"/material", fmt::format("there is no material named '{}'", material_), {"name one of /materials"}});
  const double e = state.materials[*index].youngs_modulus;
  if (!(e > 0))
    throw ParameterError({"/material", fmt::format("material '{}' has no youngs_modulus, so p/E is undefined", material_),
                          {"give it youngs_modulus, or name another material"}});
  return e;
}

void PressureSliceWriter::check(const SimulationState& state) const {
  if (!state.fluid.active)
    throw ParameterError({"", "writer.pressure_slice needs a fluid, and the case has none", {"select a /fluid solver and a /grid"}});
  modulus(state);
}

void PressureSliceWriter::initialize(const SimulationState&, const RunContext& run) {
  out_ = &run.files->series(file_, "time_s,ix,iz,x_m,z_m,z_over_H,pressure_Pa,p_over_E");
}

void PressureSliceWriter::write(const SimulationState& state) {
  const FluidGrid& g = state.fluid;
  const double e = modulus(state), h = g.z_top - g.z_bottom;
  const std::vector<double> p = pressure_slice(g, kind_);
  const std::size_t nx = g.cells[0];
  for (std::size_t iz = 0; iz < g.cells[2]; ++iz)
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const double x = g.x0 + (static_cast<double>(ix) + 0.5) * g.dx();
      const double z = (static_cast<double>(iz) + 0.5) * g.dz();  // above the bottom bound
      const double v = p[ix + nx * iz];
      *out_ << fmt::format("{:.9g},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", state.step.time, ix, iz, x,
                           g.z_bottom + z, z / h, v, v / e);
    }
}

}  // namespace quicksand::io
