#pragma once
#include <cstddef>

#include "quicksand/fluid/fluid_grid.hpp"

namespace quicksand {

// Read-only measures of the fluid grid for writers and tests: surface pressures, pressures at a
// height, and the vertical fluid flux. Heights in m, pressures in Pa (excess over hydrostatic),
// fluxes positive upward (+z).

/// Mean excess pressure on the base surface, as the solvers define it: the prescribed p_base, Pa.
double base_surface_pressure(const FluidGrid& g);

/// Mean excess pressure on the top surface, as face_pressures() defines it: 0 when drained, the
/// mean of the top layer's cell pressures when undrained, Pa.
double top_surface_pressure(const FluidGrid& g);

/// Layer-mean excess pressure at height z, Pa: linear between the base surface (z_bottom), the
/// layer centres z_bottom + (iz + 1/2) dz and the top surface (z_top); z is clamped to the
/// domain.
double pressure_at_height(const FluidGrid& g, double z);

/// Superficial (Darcy) velocity of cell c along z relative to the solid, m/s: with the Darcy
/// solver q = -(k/eta) dp/dz from the cell's face pressures (whose flux-continuous means make it
/// the mean of the solver's own fluxes through the cell's bottom and top faces); with a solver
/// that carries a fluid velocity, eps (u_f - u_s).
double darcy_velocity_z(const FluidGrid& g, std::size_t c);

/// Fluid volume flux up through horizontal face `face` (0 the base surface, nz the top surface,
/// k between layers k-1 and k) over the whole domain, m^3/s, relative to the solid. Darcy solver:
/// its two-point flux k_cell (p_cell - p_face) / (eta dz/2) per unit area from the cell below
/// (above, for the base), which equals the harmonic-mean flux of darcy_compressible and its
/// base_inflow at face 0; 0 through an undrained top. With a fluid velocity: at the base the
/// solver's base_inflow less eps u_s A of the base layer; elsewhere eps (u_f - u_s) times the
/// area, the mean of the two cells beside the face (the top cell at the top).
double vertical_flux(const FluidGrid& g, std::size_t face);

/// The horizontal face nearest to height z (clamped to 0..nz).
std::size_t nearest_face(const FluidGrid& g, double z);

}  // namespace quicksand
