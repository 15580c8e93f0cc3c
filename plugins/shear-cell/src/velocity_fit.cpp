#include "velocity_fit.hpp"

#include <algorithm>
#include <cmath>

namespace quicksand::shear {

ZGradient solve(const ZFitMoments& m, double min_spread) {
  ZGradient g;
  const double spread = m.spread();
  if (!(m.w > 0) || !(spread > min_spread * min_spread)) return g;
  const double z_mean = m.wz / m.w;
  for (int k = 0; k < 3; ++k) g.dv_dz[k] = (m.wzv[k] / m.w - z_mean * m.wv[k] / m.w) / spread;
  g.fitted = true;
  return g;
}

std::vector<ZGradient> fit_bin_gradients(const ParticleArrays& p, const HeightBins& bins, double window,
                                         double min_spread) {
  std::vector<ZFitMoments> moments(bins.count);
  const double w = bins.width(), half = 0.5 * window, n = static_cast<double>(bins.count);
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Bins k whose centre c_k = c_0 + k w lies within `half` of the particle's centre.
    const double s = (p.z[i] - bins.centre(0)) / w;
    const double first = std::max(std::ceil(s - half / w), 0.0), last = std::min(std::floor(s + half / w), n - 1);
    const double volume = p.radius[i] * p.radius[i] * p.radius[i];  // 4 pi / 3 cancels
    for (double k = first; k <= last; ++k) {
      const auto b = static_cast<std::size_t>(k);
      moments[b].add(volume, p.z[i] - bins.centre(b), p.vx[i], p.vy[i], p.vz[i]);
    }
  }
  std::vector<ZGradient> out(bins.count);
  for (std::size_t b = 0; b < bins.count; ++b) out[b] = solve(moments[b], min_spread);
  return out;
}

}  // namespace quicksand::shear
