#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "quicksand/state/simulation_state.hpp"

namespace quicksand::shear {

// What the shear cell's probes (shear, rheology, layer_profiles, stress) read off the plates and the
// fluid, defined once (docs/conventions.md, shear-cell quantities). SI units, stresses
// compression-positive.

/// The stresses on a top plate from its last substep's forces over its `area`.
struct PlateStresses {
  double tau = 0;      ///< -F_x / A, Pa: positive when the layer resists the plate moving along +x
  double sigma_n = 0;  ///< (F_z + F_fluid,z) / A, Pa: the total normal stress the servo holds
  double sigma_c = 0;  ///< F_z / A, Pa: the contacts' share, the particle pressure P' of I and I_v
};
PlateStresses plate_stresses(const RigidPlate& plate);

/// Excess pore pressures of the layer, Pa (all 0 without a fluid).
struct LayerPressures {
  double base = 0;  ///< the grid's prescribed base pressure
  double mean = 0;  ///< the mean of the cells' pressures, every cell weighted alike
  double top = 0;   ///< 0 under a drained top, else the solver's p_top
  /// The one named by a probe's `pressure` key: "base", "top", else the mean.
  double chosen(const std::string& which) const { return which == "base" ? base : which == "top" ? top : mean; }
};
LayerPressures layer_pressures(const FluidGrid& g);

/// mu_app = tau / (sigma_n - p), 0 when sigma_n = p.
inline double apparent_friction(double tau, double sigma_n, double p) {
  return sigma_n - p != 0 ? tau / (sigma_n - p) : 0.0;
}

/// The heights of the sheared layer, m.
struct LayerBounds {
  double bottom = 0, top = 0;
  double height() const { return top - bottom; }  ///< H, m
};

/// The layer between the fluid grid's bounds when a fluid is active; else between the top
/// plate's lowest member bottom (z - r) and the bottom plate's highest member top (z + r), or
/// z = 0 without a bottom plate.
LayerBounds layer_bounds(const SimulationState& state, std::size_t top, std::optional<std::size_t> bottom);

/// The layer's horizontal area, m^2: the fluid grid's when a fluid is active, else the top plate's `area`.
double layer_area(const SimulationState& state, std::size_t top);

/// Porosity of the layer, 1 - V_s / (A H): V_s the layer's solid (every particle but the plates'
/// members) inside `bounds` by exact sphere-slab volumes, A = layer_area().
double bulk_porosity(const SimulationState& state, std::size_t top, const LayerBounds& bounds);

}  // namespace quicksand::shear
