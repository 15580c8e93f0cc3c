#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "quicksand/io/binary_stream.hpp"

namespace quicksand {

/// What a particle is doing: integrated freely, held fixed, or moved as part of a rigid body.
enum class ParticleMotion : std::uint8_t { free = 0, frozen = 1, rigid_body = 2 };

/// One particle's initial values, for insertion (SI units).
struct ParticleSeed {
  double position[3] = {0, 0, 0};  ///< m
  double velocity[3] = {0, 0, 0};  ///< m/s
  double angular_velocity[3] = {0, 0, 0};  ///< rad/s
  double radius = 0;               ///< m, > 0
  std::int32_t material = 0;       ///< index into the material table
};

/// Spheres in structure-of-arrays layout (one contiguous array per component), SI units.
///
/// The first size() entries of every array are the local particles. Periodic images (ghosts)
/// follow them, from size() to total(): copies of local particles shifted by a box period, made
/// at each neighbour-list build, whose positions and velocities are refreshed from their owners
/// every substep and whose forces are added back to their owners (the mechanism that domain
/// decomposition will reuse for neighbouring ranks). Forces and torques are the sums of the
/// current DEM substep.
struct ParticleArrays {
  std::vector<double> x, y, z;     ///< position of the centre, m
  std::vector<double> vx, vy, vz;  ///< velocity, m/s
  std::vector<double> wx, wy, wz;  ///< angular velocity, rad/s
  std::vector<double> fx, fy, fz;  ///< force, N
  std::vector<double> tx, ty, tz;  ///< torque about the centre, N m
  /// Fluid force (pressure gradient, drag, buoyancy) of the last coupling update, N; the loop
  /// adds it to f every substep.
  std::vector<double> fluid_fx, fluid_fy, fluid_fz;
  /// Drag coefficient f of the last deposit (F_drag = f (u_f - v)), kg/s; 0 without a fluid velocity.
  std::vector<double> drag_coefficient;
  std::vector<double> rx, ry, rz;  ///< accumulated rotation vector, integral of w dt, rad
  std::vector<double> turned;      ///< accumulated rotation magnitude, integral of |w| dt, rad
  std::vector<double> radius;      ///< m
  std::vector<double> mass;        ///< kg
  std::vector<double> inertia;     ///< moment of inertia of a solid sphere, kg m^2
  std::vector<std::uint64_t> tag;  ///< identity, unique and stable (reordering keeps it)
  std::vector<std::int32_t> material;   ///< index into the material table
  std::vector<ParticleMotion> motion;   ///< how the integrator treats the particle
  std::vector<std::int32_t> body;       ///< rigid plate the particle belongs to, -1 for none
  std::vector<std::uint32_t> owner;     ///< for ghost g (index size() + k): owner[k], a local index
  std::vector<std::array<double, 3>> ghost_shift;  ///< for ghost k: position = owner's + shift, m

  /// Number of local particles.
  std::size_t size() const { return local_; }
  /// Number of local particles plus ghosts.
  std::size_t total() const { return x.size(); }
  /// Reserves room for `n` particles in every array.
  void reserve(std::size_t n);
  /// Appends a free solid sphere of density `density` (kg/m^3) with the next tag; drops ghosts.
  void add(const ParticleSeed& seed, double density);
  /// Sets every force and torque (local and ghost) to zero.
  void clear_forces();

  /// Removes every ghost (keeps the capacity).
  void clear_ghosts();
  /// Appends a ghost of local particle `i` shifted by `shift` (m).
  void add_ghost(std::size_t i, const std::array<double, 3>& shift);
  /// Copies positions and velocities from each ghost's owner (shifted).
  void update_ghosts();
  /// Adds each ghost's force and torque to its owner's.
  void fold_ghost_forces();
  /// Reorders the local particles as `order` (a permutation of 0..size()-1); drops ghosts.
  void permute(const std::vector<std::uint32_t>& order);

  /// Doubles in one particle's record (every array, integers bit for bit): what migrates
  /// between ranks with the particle.
  static std::size_t record_size();
  /// Where a record holds the tag (after the 26 arrays of doubles; x, y, z are its first three).
  static constexpr std::size_t record_tag = 26;
  /// Appends particle `s`'s record (a local or a ghost) to `out`.
  void pack(std::size_t s, std::vector<double>& out) const;
  /// Appends a local particle from a record of pack(); drops ghosts. Its tag is kept.
  void append_local(const double* record);
  /// Keeps the local particles whose `keep` is non-zero, in order; drops ghosts.
  void keep_locals(const std::vector<std::uint8_t>& keep);
  /// Appends a ghost of a particle that another rank (or a periodic image on this one, through
  /// the decomposition's exchange) owns, from a record of pack() shifted by `shift` (m). Its
  /// owner is given as 0 (no local owner: the decomposition refreshes it and returns its forces).
  void add_remote_ghost(const double* record, const std::array<double, 3>& shift);
  /// Largest tag given so far plus one (the next add()).
  std::uint64_t next_tag() const { return next_tag_; }

  /// Writes every array, ghosts included, for a checkpoint.
  void save(io::BinaryWriter& out) const;
  /// Reads what save() wrote.
  void restore(io::BinaryReader& in);

 private:
  void resize_all(std::size_t n);
  std::size_t local_ = 0;
  std::uint64_t next_tag_ = 0;
};

}  // namespace quicksand
