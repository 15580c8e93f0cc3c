#include "layer_profile.hpp"

#include <algorithm>

#include "velocity_fit.hpp"

namespace quicksand::shear {

LayerProfile measure_profile(const ParticleArrays& p, const HeightBins& bins, double area,
                             const std::vector<std::size_t>& contacts, double window, double min_spread) {
  const std::size_t n = bins.count;
  LayerProfile out;
  std::vector<double> volume(n, 0.0), free_volume(n, 0.0);
  for (auto* v : {&out.solid_fraction, &out.diameter, &out.vx, &out.rotation, &out.rotation_rate, &out.coordination})
    v->assign(n, 0.0);
  double d_sum = 0, v_sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!layer_solid(p, i)) continue;
    const double w = std::sqrt(p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    const bool free = p.motion[i] == ParticleMotion::free;
    for_each_bin_volume(bins, p.z[i], p.radius[i], [&](std::size_t k, double v) {
      volume[k] += v, d_sum += v * 2 * p.radius[i], v_sum += v;
      out.diameter[k] += v * 2 * p.radius[i], out.vx[k] += v * p.vx[i];
      out.rotation[k] += v * p.turned[i], out.rotation_rate[k] += v * w;
      if (free) free_volume[k] += v, out.coordination[k] += v * static_cast<double>(contacts[i]);
    });
  }
  const double bin_volume = area * bins.width();
  for (std::size_t k = 0; k < n; ++k) {
    out.solid_fraction[k] = volume[k] / bin_volume;
    const double inv = volume[k] > 0 ? 1.0 / volume[k] : 0.0;
    out.diameter[k] = volume[k] > 0 ? out.diameter[k] * inv : (v_sum > 0 ? d_sum / v_sum : 0.0);
    out.vx[k] *= inv, out.rotation[k] *= inv, out.rotation_rate[k] *= inv;
    out.coordination[k] = free_volume[k] > 0 ? out.coordination[k] / free_volume[k] : 0.0;
  }
  const auto gradients = fit_bin_gradients(p, bins, window, min_spread);
  out.shear_rate.resize(n), out.volumetric_rate.resize(n), out.fitted.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.shear_rate[k] = gradients[k].dv_dz[0];
    out.volumetric_rate[k] = -gradients[k].dv_dz[2];
    out.fitted[k] = gradients[k].fitted;
  }
  return out;
}

double finite_median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

void StrainHistory::advance(double time, const std::vector<double>& volumetric_rate, const std::vector<double>& shear_rate) {
  if (!started) {
    volumetric.assign(volumetric_rate.size(), 0.0), shear.assign(shear_rate.size(), 0.0);
    started = true;
  } else {
    const double dt = time - last_time;
    for (std::size_t k = 0; k < volumetric.size(); ++k) {
      volumetric[k] += 0.5 * dt * (last_volumetric_rate[k] + volumetric_rate[k]);
      shear[k] += 0.5 * dt * (last_shear_rate[k] + shear_rate[k]);
    }
  }
  last_volumetric_rate = volumetric_rate, last_shear_rate = shear_rate, last_time = time;
}

double StrainHistory::layer_shear() const {
  double s = 0;
  for (const double g : shear) s += g;
  return shear.empty() ? 0.0 : s / static_cast<double>(shear.size());
}

void StrainHistory::save(io::BinaryWriter& out) const {
  out.vector(volumetric), out.vector(shear), out.vector(last_volumetric_rate), out.vector(last_shear_rate);
  out.value(last_time), out.value<std::uint8_t>(started);
}

void StrainHistory::restore(io::BinaryReader& in) {
  in.vector(volumetric), in.vector(shear), in.vector(last_volumetric_rate), in.vector(last_shear_rate);
  in.value(last_time);
  started = in.flag("the layer profiles' started flag");
}

}  // namespace quicksand::shear
