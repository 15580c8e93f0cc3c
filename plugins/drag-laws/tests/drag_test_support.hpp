#pragma once
#include <cmath>
#include <numbers>

#include "quicksand/interfaces/drag_law.hpp"

// The reference case of docs/theory.md §4: a 1 mm sphere in water, and what the tests share.
namespace quicksand::drag::fixture {

inline constexpr double diameter = 1e-3;         // m
inline constexpr double water_density = 1000.0;  // kg/m^3
inline constexpr double water_viscosity = 1e-3;  // Pa s

/// The flow state of a 1 mm sphere in water at fluid fraction `eps` and slip `speed` [m/s].
inline DragInput water(double eps, double speed) {
  return DragInput{eps, diameter, speed, water_density, water_viscosity};
}

/// The slip speed [m/s] at which rho d |u| / mu equals `re` for a 1 mm sphere in water.
inline double speed_at_reynolds(double re) {
  return re * water_viscosity / (water_density * diameter);
}

/// The relative tolerance of a value printed to `figures` significant figures: half a unit in the
/// last figure, relative to a leading digit of 1 (the widest case), i.e. 5 x 10^-figures.
inline double printed_tolerance(int figures) { return 5.0 * std::pow(10.0, -figures); }

/// Terminal speed [m/s] of a particle whose drag coefficient at speed u is `coefficient(u)` [kg/s]
/// and whose submerged weight is `weight` [N]: the root of f(u) u = weight, by bisection on
/// [0, 100] m/s to 1e-13 m/s (f(u) u grows with u for every law here).
template <class Coefficient>
double terminal_speed(Coefficient coefficient, double weight) {
  double low = 0.0;
  double high = 100.0;
  while (high - low > 1e-13) {
    const double mid = 0.5 * (low + high);
    (coefficient(mid) * mid > weight ? high : low) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace quicksand::drag::fixture
