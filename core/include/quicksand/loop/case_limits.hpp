#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "quicksand/dem/neighbour_list.hpp"
#include "quicksand/state/domain.hpp"
#include "quicksand/state/particle_arrays.hpp"

namespace quicksand {

/// Memory a run needs per particle, bytes: the peak resident size of Hertz-Mindlin lattices of
/// 1e5 and 1.6e5 spheres differs by 550 bytes a sphere (docs/reliability.md), with three listed
/// pairs a sphere; a dense random packing lists about twice as many, so 1000. It covers the
/// particle arrays, the neighbour lists with their history, and the scratch arrays.
inline constexpr double bytes_per_particle = 1000;

/// The machine's memory, bytes: MemTotal of /proc/meminfo (infinity where it cannot be read).
double machine_memory();

/// Refuses (ParameterError at `pointer`) `count` more particles on top of `before` when their
/// projected memory, (before + count) x bytes_per_particle, exceeds `available` bytes.
void check_particle_memory(double before, double count, double available, const std::string& pointer);

/// Refuses (ParameterError at `pointer`) the first of particles [first, last) whose centre lies
/// outside the box along a periodic axis, or behind one of the walls (its centre on the side
/// the normal points away from).
void check_inside_domain(const ParticleArrays& p, std::size_t first, std::size_t last, const Domain& domain,
                         const std::string& pointer);

/// The deepest contact of the current lists: its overlap as a fraction of the pair's radii sum
/// r_i + r_j (of the radius R for a wall contact), with the particles' tags.
struct DeepestOverlap {
  double fraction = 0;        ///< delta / (r_i + r_j), or delta / R against a wall
  double overlap = 0;         ///< delta, m
  std::uint64_t tag_a = 0;    ///< the (first) particle's tag
  std::int64_t tag_b = -1;    ///< the other particle's tag; -1 for a wall
  std::size_t wall = 0;       ///< the wall's index where tag_b is -1
};

/// The particle that moves farthest in one DEM step for its size: the largest |v| dt / R.
struct FastestTravel {
  double fraction = 0;     ///< |v| dt / R
  double speed = 0;        ///< |v|, m/s
  std::uint64_t tag = 0;   ///< its tag
};

/// The largest |v| dt / R among the local particles, for a DEM step of `dt` s.
FastestTravel fastest_travel(const ParticleArrays& p, double dt);

/// The deepest overlap among the pairs and wall contacts (positions of locals and ghosts as
/// they are now).
DeepestOverlap deepest_overlap(const ParticleArrays& p, const dem::PairList& pairs, const dem::WallPairList& walls,
                               const std::vector<Wall>& wall_planes);

}  // namespace quicksand
