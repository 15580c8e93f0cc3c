#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace quicksand {

/// What a particle is doing: integrated freely, held fixed, or moved as part of a rigid body.
enum class ParticleMotion : std::uint8_t { free = 0, frozen = 1, rigid_body = 2 };

/// One particle's initial values, for insertion (SI units).
struct ParticleSeed {
  double position[3] = {0, 0, 0};  ///< m
  double velocity[3] = {0, 0, 0};  ///< m/s
  double radius = 0;               ///< m, > 0
  std::int32_t material = 0;       ///< index into the material table
};

/// Spheres in structure-of-arrays layout (one contiguous array per component), SI units.
/// Forces and torques are the sums accumulated during the current DEM substep.
struct ParticleArrays {
  std::vector<double> x, y, z;     ///< position of the centre, m
  std::vector<double> vx, vy, vz;  ///< velocity, m/s
  std::vector<double> wx, wy, wz;  ///< angular velocity, rad/s
  std::vector<double> fx, fy, fz;  ///< force, N
  std::vector<double> tx, ty, tz;  ///< torque about the centre, N m
  std::vector<double> radius;      ///< m
  std::vector<double> mass;        ///< kg
  std::vector<double> inertia;     ///< moment of inertia of a solid sphere, kg m^2
  std::vector<std::int32_t> material;   ///< index into the material table
  std::vector<ParticleMotion> motion;   ///< how the integrator treats the particle

  /// Number of particles.
  std::size_t size() const { return x.size(); }
  /// Reserves room for `n` particles in every array.
  void reserve(std::size_t n);
  /// Appends a free solid sphere of density `density` (kg/m^3).
  void add(const ParticleSeed& seed, double density);
  /// Sets every force and torque to zero.
  void clear_forces();
};

}  // namespace quicksand
