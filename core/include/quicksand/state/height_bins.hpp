#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "quicksand/state/particle_arrays.hpp"

namespace quicksand::shear {

/// Volume of a sphere of radius r (m) centred at height zc (m) that lies between the
/// horizontal planes z = lo and z = hi (lo <= hi), m^3: exact, the difference of two spherical
/// caps, pi [r^2 s - s^3/3] between s = lo - zc and hi - zc clamped to [-r, r].
inline double sphere_slab_volume(double zc, double r, double lo, double hi) {
  const auto f = [r](double s) {
    s = std::clamp(s, -r, r);
    return r * r * s - s * s * s / 3.0;
  };
  return std::numbers::pi * (f(hi - zc) - f(lo - zc));
}

/// `count` bins of equal height between `bottom` and `top` (m), bin 0 the lowest.
struct HeightBins {
  double bottom = 0, top = 0;
  std::size_t count = 1;
  double width() const { return (top - bottom) / static_cast<double>(count); }           ///< m
  double lower(std::size_t k) const { return bottom + static_cast<double>(k) * width(); }  ///< m
  double centre(std::size_t k) const { return lower(k) + 0.5 * width(); }                  ///< m
  /// The bins a sphere spanning [zc - r, zc + r] overlaps, as [first, last) (empty when it misses them all).
  std::pair<std::size_t, std::size_t> overlapped(double zc, double r) const;
};

/// Calls visit(k, v) for every bin k that the sphere (zc, r) overlaps, with v the sphere's
/// volume inside bin k, m^3 (the parts outside [bottom, top] are left out).
template <class Visit>
void for_each_bin_volume(const HeightBins& bins, double zc, double r, Visit&& visit) {
  const auto [first, last] = bins.overlapped(zc, r);
  for (std::size_t k = first; k < last; ++k) {
    const double v = sphere_slab_volume(zc, r, bins.lower(k), bins.lower(k) + bins.width());
    if (v > 0) visit(k, v);
  }
}

/// Whether particle i is part of the layer's solid: every particle but the plates' members
/// (frozen particles count), as the fluid coupling deposits them (docs/conventions.md).
inline bool layer_solid(const ParticleArrays& p, std::size_t i) { return p.body[i] < 0; }

/// Solid volume of the layer's particles (layer_solid) inside each bin, m^3: a particle split
/// across bins counts in each by its volume inside it. Local particles only (no ghosts: a
/// sphere across a periodic x or y face counts whole).
std::vector<double> bin_solid_volumes(const ParticleArrays& p, const HeightBins& bins);

}  // namespace quicksand::shear
