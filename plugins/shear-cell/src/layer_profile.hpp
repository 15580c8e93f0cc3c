#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "quicksand/state/height_bins.hpp"
#include "quicksand/io/binary_stream.hpp"
#include "quicksand/state/particle_arrays.hpp"

namespace quicksand::shear {

/// One sample's height profile of a layer (docs/plugins/probe/layer_profiles.md), per bin.
/// Particle means are weighted by each particle's volume inside the bin (sphere_slab_volume),
/// over the layer's solid (layer_solid); an empty bin has means 0. SI units.
struct LayerProfile {
  std::vector<double> solid_fraction;   ///< phi_s = solid volume / (A dz)
  std::vector<double> diameter;         ///< mean particle diameter d, m (the layer's mean in an empty bin)
  std::vector<double> vx;               ///< mean v_x, m/s
  std::vector<double> rotation;         ///< mean accumulated rotation magnitude (ParticleArrays::turned), rad
  std::vector<double> rotation_rate;    ///< mean |omega|, rad/s
  std::vector<double> coordination;     ///< mean contact count of the free particles (Z of the bin)
  std::vector<double> shear_rate;       ///< fitted d v_x / dz, 1/s
  std::vector<double> volumetric_rate;  ///< fitted -d v_z / dz, 1/s: compaction positive
  std::vector<std::uint8_t> fitted;     ///< 1 where the velocity fit had enough spread in height
};

/// The profile of `p` on `bins` over a horizontal area `area` (m^2). `contacts[i]` is local
/// particle i's number of touching contacts with free particles (0 for non-free ones);
/// `window` and `min_spread` as fit_bin_gradients() takes them, m.
LayerProfile measure_profile(const ParticleArrays& p, const HeightBins& bins, double area,
                             const std::vector<std::size_t>& contacts, double window, double min_spread);

/// Kozeny-Carman permeability k = d^2 n^3 / (C_K (1 - n)^2), m^2 (docs/theory.md §5); NaN
/// for n >= 1 (an empty bin) or n <= 0.
inline double kozeny_carman(double d, double n, double c_k) {
  return n > 0 && n < 1 ? d * d * n * n * n / (c_k * (1 - n) * (1 - n)) : std::nan("");
}

/// Median of the finite values of `v` (NaN when none): the mean of the two middle ones for an even count.
double finite_median(std::vector<double> v);

/// The running integrals of a profile's strain rates over the samples, per bin (trapezoidal in
/// time between samples): volumetric strain eps_v(z, t) (compaction positive) and shear strain
/// gamma(z, t), both 0 at the first sample.
struct StrainHistory {
  std::vector<double> volumetric, shear;     ///< eps_v and gamma per bin
  std::vector<double> last_volumetric_rate, last_shear_rate;
  double last_time = 0;
  bool started = false;
  /// Adds the interval from the last sample to `time` (s) with this sample's rates (1/s).
  void advance(double time, const std::vector<double>& volumetric_rate, const std::vector<double>& shear_rate);
  /// The layer's shear strain: the height mean of gamma(z, t) over the bins.
  double layer_shear() const;
  void save(io::BinaryWriter& out) const;
  void restore(io::BinaryReader& in);
};

/// Cumulative dilatancy D = -eps_v / |gamma| (positive = dilation, the paper's sign, with |gamma| so
/// that shear along -x keeps it); 0 while |gamma| < 1e-12.
inline double dilatancy(double eps_v, double gamma) { return std::abs(gamma) < 1e-12 ? 0.0 : -eps_v / std::abs(gamma); }

}  // namespace quicksand::shear
