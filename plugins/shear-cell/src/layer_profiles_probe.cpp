#include "layer_profiles_probe.hpp"

#include <fmt/format.h>

#include <cmath>

#include "quicksand/state/layer_measures.hpp"
#include "plate_lookup.hpp"
#include "quicksand/dem/contact_graph.hpp"
#include "quicksand/errors.hpp"
#include "quicksand/fluid/fluid_measures.hpp"

namespace quicksand::shear {

LayerProfilesProbe::LayerProfilesProbe(Parameters& params)
    : top_name_(params.has("plate") ? params.string("plate") : ""),
      bottom_name_(params.has("bottom") ? params.string("bottom") : ""),
      material_(params.has("material") ? params.string("material") : ""),
      file_(params.string("file")),
      fit_width_(params.number("fit_width")),
      c_k_(params.number("kozeny_constant")) {
  if (params.has("bins")) bins_ = params.integer("bins");
  if (params.has("bin_width")) bin_width_ = params.number("bin_width");
  if (bins_ && bin_width_)
    throw ParameterError({"/bin_width", "both bins and bin_width are given", {"give one of them"}});
}

void LayerProfilesProbe::check(const SimulationState& state) const {
  if (!top_name_.empty()) plate_index(state.plates, top_name_);
  if (!bottom_name_.empty()) plate_index(state.plates, bottom_name_, "/bottom");
  if (!state.fluid.active && top_name_.empty())
    throw ParameterError({"/plate", "without a fluid the layer's top is a plate, and none is named",
                          {"name the top plate in /plate (and the bottom one in /bottom)"}});
  if (!state.fluid.active && !bins_ && !bin_width_)
    throw ParameterError({"/bins", "without a fluid there are no grid layers to use", {"give bins or bin_width"}});
  if (!material_.empty()) {
    const auto m = state.materials.index_of(material_);
    if (!m) throw ParameterError({"/material", fmt::format("there is no material named '{}'", material_), {"name one of /materials"}});
    if (!state.materials[*m].has_elasticity())
      throw ParameterError({"/material", fmt::format("material '{}' has no youngs_modulus for p/E", material_), {}});
  }
}

void LayerProfilesProbe::initialize(const SimulationState& state, const RunContext& run) {
  check(state);
  if (!top_name_.empty()) top_ = plate_index(state.plates, top_name_);
  if (!bottom_name_.empty()) bottom_ = plate_index(state.plates, bottom_name_, "/bottom");
  if (!material_.empty()) youngs_ = state.materials[*state.materials.index_of(material_)].youngs_modulus;
  out_ = &run.files->series(file_, header(state));
}

std::string LayerProfilesProbe::header(const SimulationState& state) const {
  std::string h =
      "time_s,bin,z_m,z_over_H,solid_fraction,porosity,porosity_change,vx_m_s,rotation_rad,rotation_rate_rad_s,"
      "coordination,shear_rate_1_s,volumetric_strain_rate_1_s,shear_strain,volumetric_strain,dilatancy,k_eff_m2,"
      "log10_k_ratio";
  if (state.fluid.active) h += ",pressure_Pa";
  if (state.fluid.active && youngs_ > 0) h += ",p_over_E";
  return h;
}

// The bins between the layer's bounds: the fluid's layers unless bins or bin_width is given
// (bin_width fixes the count at the first sample: round(H0 / bin_width), at least 1).
HeightBins LayerProfilesProbe::bins_of(const SimulationState& state) const {
  const LayerBounds b = top_ ? layer_bounds(state, *top_, bottom_) : LayerBounds{state.fluid.z_bottom, state.fluid.z_top};
  std::size_t count = count_;
  if (count == 0)
    count = bins_ ? static_cast<std::size_t>(*bins_)
                  : bin_width_ ? static_cast<std::size_t>(std::max(1.0, std::round(b.height() / *bin_width_)))
                               : state.fluid.cells[2];
  return {b.bottom, b.top, count};
}

// gamma of D: the plates' relative x displacement since the first sample over H0
// (docs/conventions.md) with a top plate, else the height mean of the fitted gamma(z, t).
double LayerProfilesProbe::layer_shear_strain(const SimulationState& state, double height, bool first) {
  if (!top_) return history_.layer_shear();
  const double x = state.plates[*top_].displacement[0] - (bottom_ ? state.plates[*bottom_].displacement[0] : 0.0);
  if (first) x0_ = x, h0_ = height;
  return (x - x0_) / h0_;
}

void LayerProfilesProbe::sample(const SimulationState& state) {
  const HeightBins bins = bins_of(state);
  count_ = bins.count;
  const auto& p = state.particles;
  std::vector<std::size_t> contacts(p.size(), 0);
  for (const auto& [a, b] : dem::touching_contacts(state)) ++contacts[a], ++contacts[b];
  const double area = state.fluid.active ? state.fluid.area() : top_ ? state.plates[*top_].area : 0.0;
  const LayerProfile prof = measure_profile(p, bins, area, contacts, fit_width_ * bins.width(), 0.05 * bins.width());
  std::vector<double> k(count_);
  for (std::size_t b = 0; b < count_; ++b) k[b] = kozeny_carman(prof.diameter[b], 1 - prof.solid_fraction[b], c_k_);
  const bool first = n0_.empty();
  if (first) {
    n0_.resize(count_);
    for (std::size_t b = 0; b < count_; ++b) n0_[b] = 1 - prof.solid_fraction[b];
    k_ref_ = finite_median(k);
  }
  history_.advance(state.step.time, prof.volumetric_rate, prof.shear_rate);
  const double h = bins.top - bins.bottom, gamma = layer_shear_strain(state, h, first);
  for (std::size_t b = 0; b < count_; ++b) {
    const double z = bins.centre(b), n = 1 - prof.solid_fraction[b];
    *out_ << fmt::format("{:.9e},{},{:.9e},{:.6f},{:.9g},{:.9g},{:.9g},{:.9e},{:.9e},{:.9e},{:.6f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}",
                         state.step.time, b, z, (z - bins.bottom) / h, prof.solid_fraction[b], n, n - n0_[b], prof.vx[b],
                         prof.rotation[b], prof.rotation_rate[b], prof.coordination[b], prof.shear_rate[b],
                         prof.volumetric_rate[b], history_.shear[b], history_.volumetric[b],
                         dilatancy(history_.volumetric[b], gamma), k[b], std::log10(k[b] / k_ref_));
    if (state.fluid.active) {
      const double pressure = pressure_at_height(state.fluid, z);
      *out_ << fmt::format(",{:.9e}", pressure);
      if (youngs_ > 0) *out_ << fmt::format(",{:.9e}", pressure / youngs_);
    }
    *out_ << "\n";
  }
}

void LayerProfilesProbe::save(io::BinaryWriter& out) const {
  out.value(count_), out.vector(n0_), out.value(k_ref_), out.value(x0_), out.value(h0_);
  history_.save(out);
}

void LayerProfilesProbe::restore(io::BinaryReader& in) {
  in.value(count_), in.vector(n0_), in.value(k_ref_), in.value(x0_), in.value(h0_);
  history_.restore(in);
  if (n0_.size() != (n0_.empty() ? 0 : count_) || history_.volumetric.size() != n0_.size())
    throw io::CheckpointError("damaged checkpoint: the layer profiles' bin counts disagree");
}

}  // namespace quicksand::shear
