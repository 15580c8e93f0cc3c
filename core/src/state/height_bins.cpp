#include "quicksand/state/height_bins.hpp"

namespace quicksand::shear {

std::pair<std::size_t, std::size_t> HeightBins::overlapped(double zc, double r) const {
  const double w = width();
  const double lo = std::floor((zc - r - bottom) / w), hi = std::floor((zc + r - bottom) / w);
  const double n = static_cast<double>(count);
  if (hi < 0 || lo >= n) return {0, 0};
  return {static_cast<std::size_t>(std::max(lo, 0.0)), static_cast<std::size_t>(std::min(hi + 1, n))};
}

std::vector<double> bin_solid_volumes(const ParticleArrays& p, const HeightBins& bins) {
  std::vector<double> volume(bins.count, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (layer_solid(p, i)) for_each_bin_volume(bins, p.z[i], p.radius[i], [&](std::size_t k, double v) { volume[k] += v; });
  return volume;
}

}  // namespace quicksand::shear
