#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "quicksand/io/binary_stream.hpp"

namespace quicksand {

/// Properties of the pore fluid, SI units. Set by the fluid solver; read by the coupling.
struct FluidProperties {
  double density = 1000;          ///< rho_f, kg/m^3
  double viscosity = 1e-3;        ///< eta (mu_f), Pa s
  double compressibility = 0;     ///< beta_f = (1/rho_f) d rho_f / dp, 1/Pa
};

/// What bounds the fluid domain below or above: the inner surface of a plate (it moves with
/// the plate) or a fixed height.
struct GridBound {
  std::string plate;  ///< plate name; empty: the fixed height `z`
  double z = 0;       ///< m, when no plate is named
};

/// The grid as a case sets it (/grid).
struct GridSpec {
  /// Target cell edges along x, y, z, m (one number in the case sets all three); each axis gets
  /// the whole number of cells nearest to its length over its target.
  std::array<double, 3> cell_size = {0, 0, 0};
  GridBound bottom, top;
};

/// The grid as built from a GridSpec: cell counts and edges per axis, at the bounds' heights
/// when it was built (z edges stretch as the bounds move afterwards).
struct GridLayout {
  std::array<std::size_t, 3> cells = {0, 0, 0};   ///< nx, ny, nz
  std::array<double, 3> cell_size = {0, 0, 0};    ///< built edges: length / count per axis, m
  std::array<double, 3> requested = {0, 0, 0};    ///< the case's targets, m
  /// Whether the built edge differs from the requested one by more than 1e-9 relative (the
  /// target did not divide the box's length or the layer's height).
  bool rounded(int axis) const;
};

/// Condition at the top of the fluid domain (docs/conventions.md).
enum class TopCondition : std::uint8_t {
  drained,    ///< p = 0 at the top surface; no fluid force on the plate
  undrained,  ///< no flux relative to the (impermeable) moving top; the fluid pushes it with p_top A
};

/// A structured grid over the fluid domain: the box's x-y extent (each of x and y periodic, or
/// closed by impermeable no-slip fluid walls at the box faces where the box is not) times
/// the height between the bottom and top bounds, with nz layers that stretch uniformly as the
/// bounds move. Cell (ix, iy, iz) has index ix + nx (iy + ny iz). Cell fields are arrays of
/// count() values (structure of arrays); the coupling writes the solid fields, the solver the
/// pressure, permeability and fluid velocity. SI units.
struct FluidGrid {
  bool active = false;                       ///< false in a dry run
  std::array<std::size_t, 3> cells = {0, 0, 0};
  double x0 = 0, y0 = 0;                     ///< lower corner of the box in x and y, m
  double lx = 0, ly = 0;                     ///< box lengths in x and y, m
  std::array<bool, 2> periodic = {true, true};  ///< x, y: periodic, else walled at the box faces (set by the grid builder)
  double z_bottom = 0, z_top = 0;            ///< current bounds, m
  double v_bottom = 0, v_top = 0;            ///< their velocities (the mesh velocity at the bounds), m/s
  std::int32_t bottom_plate = -1, top_plate = -1;  ///< plates that carry the bounds (-1: fixed)
  double bottom_offset = 0, top_offset = 0;  ///< bound minus its plate's z displacement, m
  FluidProperties fluid;
  TopCondition top = TopCondition::drained;
  double base_pressure = 0;                  ///< prescribed excess pressure at the base, Pa
  bool base_pressure_controlled = false;     ///< a controller sets base_pressure (the solver leaves it)
  double top_pressure = 0;                   ///< mean excess pressure on the top surface, Pa (set by the solver)
  double base_inflow = 0;                    ///< fluid volume flux into the domain through the base, m^3/s (set by the solver)
  double base_volume = 0;                    ///< its time integral since the start, m^3
  bool carries_velocity = false;             ///< the solver has a fluid velocity (else Darcy: no u_f)
  GridLayout layout;                         ///< as built at the start (not in checkpoints: prepare rebuilds it)
  bool one_way = false;                      ///< the fluid ignores the particles (no drag sink; set by the solver each run, not checkpointed)

  // Solid fields, deposited by the coupling once per fluid step.
  std::vector<double> solid_volume;          ///< m^3 of particle volume in the cell
  std::vector<double> solid_vx, solid_vy, solid_vz;  ///< volume-weighted solid velocity, m/s
  std::vector<double> diameter;              ///< volume-weighted particle diameter, m (mean of all where empty)
  std::vector<double> drag_sum;              ///< sum of w f_i over the cell's particles, kg/s (with a fluid velocity)
  std::vector<double> drag_vx, drag_vy, drag_vz;  ///< sum of w f_i v_i, N
  double drag_on_particles[3] = {0, 0, 0};   ///< total drag the coupling gave the particles, N
  // Fluid fields.
  std::vector<double> pressure;              ///< excess pore pressure at the cell centre, Pa
  std::vector<double> permeability;          ///< m^2
  std::vector<double> fluid_vx, fluid_vy, fluid_vz;  ///< fluid velocity, m/s (zero for Darcy)

  std::size_t count() const { return cells[0] * cells[1] * cells[2]; }
  std::size_t index(std::size_t ix, std::size_t iy, std::size_t iz) const { return ix + cells[0] * (iy + cells[1] * iz); }
  double dx() const { return lx / static_cast<double>(cells[0]); }
  double dy() const { return ly / static_cast<double>(cells[1]); }
  double dz() const { return (z_top - z_bottom) / static_cast<double>(cells[2]); }
  double cell_volume() const { return dx() * dy() * dz(); }
  /// Horizontal area of the domain, m^2.
  double area() const { return lx * ly; }
  /// Fluid fraction (porosity) of cell c, 1 - solid volume / cell volume.
  double porosity(std::size_t c) const { return 1.0 - solid_volume[c] / cell_volume(); }
  /// Sizes every field for the current cell counts (zero-filled).
  void allocate();
  /// Every cell field, for allocation and checkpoints.
  std::vector<std::vector<double>*> all_fields();
  std::vector<const std::vector<double>*> all_fields() const;
  /// Writes the grid and its fields (a checkpoint).
  void save(io::BinaryWriter& out) const;
  void restore(io::BinaryReader& in);
};

/// The next and previous cell index along a periodic axis of n cells.
inline std::size_t wrap_next(std::size_t i, std::size_t n) { return i + 1 == n ? 0 : i + 1; }
inline std::size_t wrap_prev(std::size_t i, std::size_t n) { return i == 0 ? n - 1 : i - 1; }

/// Marks a face with no cell beyond it: a z bound or the wall of a non-periodic x or y.
inline constexpr std::size_t no_neighbour = static_cast<std::size_t>(-1);

/// The cells across the six faces of cell (ix, iy, iz) (x-, x+, y-, y+, z-, z+), wrapped along a
/// periodic axis, no_neighbour at a z bound or a wall.
std::array<std::size_t, 6> face_neighbours(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz);

/// The solid velocity on the face between two cells: their velocities ua, ub weighted by their
/// solid volumes va, vb (0 between two empty cells), m/s.
inline double solid_face_velocity(double va, double ua, double vb, double ub) {
  return va + vb > 0 ? (va * ua + vb * ub) / (va + vb) : 0.0;
}

/// Excess pressure on the six faces of cell (ix, iy, iz): x-, x+, y-, y+, z-, z+. Interior faces
/// take the flux-continuous (permeability-weighted) mean of the two cells; the base face is
/// base_pressure; the top face is 0 when drained and the top cell's pressure when undrained; a
/// wall face (no flux) the cell's own pressure. Pa.
std::array<double, 6> face_pressures(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz);

/// Pressure gradient of a cell from its face pressures, Pa/m. Summed over cells times the cell
/// volume it telescopes to A (p_top - p_base) along z and 0 along a periodic x or y, which makes
/// the total z fluid force on the particles exactly (p_base - p_top) A (docs/conventions.md); along
/// a walled axis it telescopes to the walls' pressure difference.
std::array<double, 3> pressure_gradient(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz);

}  // namespace quicksand
