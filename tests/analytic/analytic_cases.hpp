#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace quicksand::test {

/// The glass of the verification cases: d = 1 mm, E = 100 MPa, nu = 0.23, rho = 2500 kg/m^3.
struct Glass {
  static constexpr double diameter = 1e-3, radius = 0.5e-3;
  static constexpr double youngs = 1e8, poisson = 0.23, density = 2500;
  static double mass();
  /// E* of two glass bodies: 1/E* = 2 (1 - nu^2) / E.
  static double e_star();
};

/// A case with `particles` (list-source entries), contact `contact`, no gravity unless given,
/// and a particle_trace of every particle at every step.
nlohmann::json contact_case(const nlohmann::json& particles, double restitution, double friction,
                            const nlohmann::json& contact, double duration);

/// Six layers of 10 x 10 glass spheres (list-source entries), neighbours in a layer just touching
/// (spacing 0.9999 d), odd layers shifted by 0.05 d along x: the sheared beds of the threads and
/// ranks tests, in a periodic box 10 x 0.9999 d wide.
nlohmann::json layered_spheres();

/// layered_spheres() in its periodic box under gravity, between a fixed bottom plate (the first
/// layer) and a top plate (the last) driven along x at `top_speed` (m/s) and free along z; a small
/// skin and reordering every other build (frequent rebuilds, reorderings, ghost changes), fluid
/// steps of 2e-5 s. Runs `duration` s; no probes.
nlohmann::json sheared_layers(double duration, double top_speed);

/// A horizontal wall at z = 0 facing up, of glass.
nlohmann::json floor_wall();

/// Rows of one tag in a particle_trace CSV.
struct Trace {
  std::vector<double> t, x, z, vx, vz, wy, fx, fz;
};
Trace read_trace(const std::filesystem::path& file, int tag);

/// Columns of 4 x 4 x 8 touching 1 mm glass spheres, the lowest layer a fixed plate "bottom", the
/// highest a plate "top" driven by `controllers`, no gravity, a shear probe every 0.1 ms.
nlohmann::json stack_case(double duration, const nlohmann::json& controllers);

/// A servo_normal_stress controller of the top plate with the time function `stress` (Pa).
nlohmann::json servo(const nlohmann::json& stress);

/// The DEM time step a run used (from its resolved.json).
double dem_time_step(const std::filesystem::path& output);

}  // namespace quicksand::test
