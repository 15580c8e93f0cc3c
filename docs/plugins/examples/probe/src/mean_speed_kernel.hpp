#pragma once
#include <algorithm>
#include <cmath>

#include "quicksand/state/particle_arrays.hpp"

namespace example_probe {

/// Speeds of the free particles, m/s (both 0 when there are none).
struct Speeds {
  double mean = 0;  ///< (1/N) sum |v_i|
  double max = 0;   ///< max |v_i|
};

/// Mean and largest speed of the free local particles of `p` (ghosts, frozen particles and
/// plate members excluded). A stateless function of the particles: it reads them only.
inline Speeds speeds_of(const quicksand::ParticleArrays& p) {
  Speeds s;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.motion[i] != quicksand::ParticleMotion::free) continue;
    const double v = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    s.mean += v;
    s.max = std::max(s.max, v);
    ++n;
  }
  if (n > 0) s.mean /= static_cast<double>(n);
  return s;
}

}  // namespace example_probe
