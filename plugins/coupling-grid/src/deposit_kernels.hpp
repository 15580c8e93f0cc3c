#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace quicksand::coupling {

/// The cells one particle touches along one axis and their weights (summing to 1).
struct AxisWeights {
  static constexpr std::size_t most = 64;
  std::size_t count = 0;
  std::array<std::size_t, most> cell{};
  std::array<double, most> weight{};
  void add(std::size_t c, double w) {
    for (std::size_t k = 0; k < count; ++k)
      if (cell[k] == c) {
        weight[k] += w;
        return;
      }
    if (count == most)
      throw std::length_error("coupling: a particle's kernel spans more than 64 cells along one axis; "
                              "lower /coupling/half_width or use larger cells");
    cell[count] = c, weight[count++] = w;
  }
};

/// One axis of the grid: `cells` cells of width `width` from `origin`, periodic or bounded.
struct Axis {
  double origin;   ///< m
  double width;    ///< cell width, m
  std::size_t cells;
  bool periodic;
};

/// Index of the cell holding coordinate x: wrapped along a periodic axis, clamped otherwise.
inline std::size_t cell_of(const Axis& a, double x) {
  const auto n = static_cast<std::int64_t>(a.cells);
  auto c = static_cast<std::int64_t>(std::floor((x - a.origin) / a.width));
  if (a.periodic) {
    c %= n;
    if (c < 0) c += n;
  } else {
    c = c < 0 ? 0 : (c >= n ? n - 1 : c);
  }
  return static_cast<std::size_t>(c);
}

/// Particle-centroid method: all of the particle in the cell of its centre.
inline AxisWeights centroid_weights(const Axis& a, double x) {
  AxisWeights w;
  w.add(cell_of(a, x), 1.0);
  return w;
}

/// Cumulative distribution of the hat (triangular) kernel of half-width 1 at s, in [0, 1].
inline double hat_cdf(double s) {
  if (s <= -1) return 0.0;
  if (s >= 1) return 1.0;
  return s < 0 ? 0.5 * (s + 1) * (s + 1) : 1.0 - 0.5 * (1 - s) * (1 - s);
}

/// Adds to `w` the cell integrals of a hat kernel of half-width h (m) centred at c, over the
/// cells it overlaps: wrapped along a periodic axis; along a bounded one the parts beyond the
/// bounds are left out.
inline void add_hat(const Axis& a, double c, double h, AxisWeights& w) {
  const auto first = static_cast<std::int64_t>(std::floor((c - h - a.origin) / a.width));
  const auto last = static_cast<std::int64_t>(std::floor((c + h - a.origin) / a.width));
  const auto n = static_cast<std::int64_t>(a.cells);
  for (std::int64_t k = first; k <= last; ++k) {
    const double lo = a.origin + static_cast<double>(k) * a.width, hi = lo + a.width;
    const double weight = hat_cdf((hi - c) / h) - hat_cdf((lo - c) / h);
    if (weight <= 0) continue;
    std::int64_t cell = k;
    if (a.periodic) {
      cell %= n;
      if (cell < 0) cell += n;
    } else if (cell < 0 || cell >= n) {
      continue;
    }
    w.add(static_cast<std::size_t>(cell), weight);
  }
}

/// Smoothed deposition: a hat kernel of half-width h (m) integrated over each cell; on a
/// bounded axis the parts of the kernel beyond a bound are reflected back inside (so the
/// weights still sum to 1). h is capped at half the bounded length. Kernel (cloud-in-cell
/// family) deposition as in Sun & Xiao (2015), J. Comput. Phys. 299:207, here with a fixed
/// hat kernel instead of their diffusion.
inline AxisWeights smoothed_weights(const Axis& a, double x, double h) {
  AxisWeights w;
  const double length = a.width * static_cast<double>(a.cells);
  if (!a.periodic) h = std::fmin(h, 0.5 * length);
  if (!(h > 0)) return centroid_weights(a, x);
  if (!a.periodic) x = std::fmin(std::fmax(x, a.origin), a.origin + length);
  add_hat(a, x, h, w);
  if (!a.periodic) {
    // The mirror images about each bound put back, reflected, what fell beyond it.
    add_hat(a, 2 * a.origin - x, h, w);
    add_hat(a, 2 * (a.origin + length) - x, h, w);
  }
  return w;
}

}  // namespace quicksand::coupling
