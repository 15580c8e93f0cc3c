#include "fluid_monitor_writer.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "quicksand/errors.hpp"
#include "quicksand/fluid/fluid_measures.hpp"

namespace quicksand::io {

namespace {
std::vector<double> heights(Parameters& params, const std::string& key) {
  return params.raw(key).get<std::vector<double>>();
}

// Flux columns through `face`: volume flux, m^3/s, and superficial velocity, m/s.
std::string flux_cells(const FluidGrid& g, std::size_t face) {
  const double q = vertical_flux(g, face);
  return fmt::format(",{:.9e},{:.9e}", q, q / g.area());
}
}  // namespace

FluidMonitorWriter::FluidMonitorWriter(Parameters& params)
    : file_(params.string("file")),
      pressure_heights_(heights(params, "pressure_heights")),
      flux_heights_(heights(params, "flux_heights")) {}

void FluidMonitorWriter::check(const SimulationState& state) const {
  if (!state.fluid.active)
    throw ParameterError({"",
                          "writer.fluid_monitor needs a fluid, and the case has none",
                          {"select a /fluid solver and a /grid"}});
}

void FluidMonitorWriter::initialize(const SimulationState&, const RunContext& run) {
  std::string header = "time_s,base_pressure_Pa,top_pressure_Pa";
  for (std::size_t k = 0; k < pressure_heights_.size(); ++k) header += fmt::format(",pressure_{}_Pa", k);
  header += ",base_flux_m3_s,base_darcy_velocity_m_s,top_flux_m3_s,top_darcy_velocity_m_s";
  for (std::size_t k = 0; k < flux_heights_.size(); ++k) header += fmt::format(",flux_{0}_m3_s,darcy_velocity_{0}_m_s", k);
  out_ = &run.files->series(file_, header);
}

void FluidMonitorWriter::write(const SimulationState& state) {
  const FluidGrid& g = state.fluid;
  *out_ << fmt::format("{:.9e},{:.9e},{:.9e}", state.step.time, base_surface_pressure(g),
                      top_surface_pressure(g));
  for (double z : pressure_heights_) *out_ << fmt::format(",{:.9e}", pressure_at_height(g, z));
  *out_ << flux_cells(g, 0) << flux_cells(g, g.cells[2]);
  for (double z : flux_heights_) *out_ << flux_cells(g, nearest_face(g, z));
  *out_ << "\n";
}

}  // namespace quicksand::io
