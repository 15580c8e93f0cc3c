#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "quicksand/state/height_bins.hpp"
#include "quicksand/state/particle_arrays.hpp"

namespace quicksand::shear {

/// Weighted moments of particle velocities against height, for the least-squares fit of an
/// affine velocity field v(z) = a + G (z - z_mean) over a window of a laterally periodic layer
/// (the reduction of the 3-D fit of Rycroft, Kamrin & Bazant 2009 to a layer, whose
/// horizontal gradients of layer means vanish). Heights relative to the window's centre, m.
struct ZFitMoments {
  double w = 0, wz = 0, wzz = 0;              ///< sum of weights, of w z, of w z^2
  std::array<double, 3> wv{}, wzv{};           ///< sum of w v_k and of w z v_k
  std::size_t samples = 0;                     ///< particles added
  void add(double weight, double z, double vx, double vy, double vz) {
    w += weight, wz += weight * z, wzz += weight * z * z, ++samples;
    const double v[3] = {vx, vy, vz};
    for (int k = 0; k < 3; ++k) wv[k] += weight * v[k], wzv[k] += weight * z * v[k];
  }
  /// The weighted variance of the heights, m^2 (0 without samples).
  double spread() const { return w > 0 ? wzz / w - (wz / w) * (wz / w) : 0.0; }
};

/// One window's fitted gradients dv_k/dz, 1/s; `fitted` false (and gradients 0) when the
/// heights' spread is below (min_spread)^2 (too few distinct heights to fit a slope).
struct ZGradient {
  std::array<double, 3> dv_dz{};  ///< d v_x/dz, d v_y/dz, d v_z/dz, 1/s
  bool fitted = false;
};
ZGradient solve(const ZFitMoments& m, double min_spread);

/// The fitted gradients of every bin of `bins`: bin k's window is the height `window` (m)
/// centred on its centre, and holds every local particle whose centre lies in it (free
/// particles and plate members, which carry the plates' velocity), weighted by its volume.
/// Shear rate = d v_x/dz, volumetric strain rate (compression positive) = -d v_z/dz.
/// A window whose heights spread less than `min_spread` (m, standard deviation) is not fitted.
std::vector<ZGradient> fit_bin_gradients(const ParticleArrays& p, const HeightBins& bins, double window,
                                         double min_spread);

}  // namespace quicksand::shear
