#pragma once
#include <array>

namespace quicksand::probes {

/// A 3 x 3 tensor, row-major: t[i][j].
using Tensor3 = std::array<std::array<double, 3>, 3>;

/// One particle-particle contact as the fabric and stress kernels see it (SI units). The pair is
/// (i, j) in either order: swapping i and j flips `normal`, `branch` and `tangential_force`
/// together and leaves every kernel's answer unchanged.
struct ContactSample {
  std::array<double, 3> normal = {0, 0, 1};  ///< unit normal, from particle i towards j
  std::array<double, 3> branch = {0, 0,
                                  0};  ///< l = x_j - x_i (j's periodic image that touches i), m
  double normal_force = 0;             ///< F_n >= 0, repulsive: the force on j is +F_n n, N
  /// Tangential force on j exerted by i, N (perpendicular to `normal`); the force on j by i is
  /// F_n n + tangential_force.
  std::array<double, 3> tangential_force = {0, 0, 0};
};

}  // namespace quicksand::probes
