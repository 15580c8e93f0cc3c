// CoupledLoop's checks of a case before the run (the time step, the particles against memory,
// the box and the walls) and of the state during it (blow-ups); the loop itself is in
// coupled_loop.cpp.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "quicksand/errors.hpp"
#include "quicksand/dem/velocity_verlet.hpp"
#include "quicksand/loop/case_limits.hpp"
#include "quicksand/loop/coupled_loop.hpp"
#include "quicksand/state/particle_measures.hpp"

namespace quicksand {

namespace {
// Relative tolerance on the comparison of the DEM step with its bound.
constexpr double time_epsilon = 1e-9;

// Translational plus rotational kinetic energy of the free particles, J.
double total_kinetic_energy(const ParticleArrays& p) {
  const KineticEnergy e = kinetic_energy(p);
  return e.translational + e.rotational;
}
}  // namespace

// Refuses a DEM step above the contact law's stability bound, unless the case allows it.
void CoupledLoop::check_stable(double dt) const {
  double bound = models_.contact->max_stable_time_step(state_);
  std::string what = "the contact law's stability bound";
  if (bound == 0) {
    bound = std::numeric_limits<double>::infinity();
    if (const auto rayleigh = smallest_rayleigh_time_if_elastic()) {
      bound = *rayleigh;
      what = "the Rayleigh time of the smallest particle, the stability bound of a Hertzian contact";
    }
  }
  if (dt <= bound * (1 + time_epsilon) || settings_.allow_unstable_time_step) return;
  throw ParameterError({"/run/dem/time_step",
                        fmt::format("the DEM step {:.4g} s is {:.3g} times {} ({:.4g} s)", dt, dt / bound, what, bound),
                        {fmt::format("allowed: at most {:.4g} s; without /run/dem/time_step the step is chosen below it", bound),
                         "set /run/dem/allow_unstable_time_step to true to run it anyway (it will likely diverge)"}});
}

std::optional<double> CoupledLoop::smallest_rayleigh_time_if_elastic() const {
  const auto& p = state_.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!state_.materials[p.material[i]].has_elasticity()) return std::nullopt;
  if (p.size() == 0) return std::nullopt;
  return smallest_rayleigh_time();
}

// What the blow-up checks of the run would stop at once is refused before it starts.
void CoupledLoop::check_initial_state() const {
  const auto& p = state_.particles;
  const FastestTravel f = fastest_travel(p, steps_.dem);
  if (f.fraction > settings_.max_travel)
    throw ParameterError({"/sources", fmt::format("particle {} starts at {:.4g} m/s: {:.3g} radii in one DEM step of {:.4g} s, "
                                                  "more than /run/check/max_travel_per_step = {:.3g}",
                                                  f.tag, f.speed, f.fraction, steps_.dem, settings_.max_travel),
                          {"give the particles slower velocities, or a smaller /run/dem/time_step"}});
  if (!neighbours_) return;
  const DeepestOverlap d = deepest_overlap(p, neighbours_->pairs(), neighbours_->wall_pairs(), state_.domain.walls);
  if (d.fraction > settings_.max_overlap)
    throw ParameterError({"/sources", fmt::format("particle {} and {} overlap by {:.3g} of their radii sum ({:.4g} m) at the start, "
                                                  "more than /run/check/max_overlap = {:.3g}",
                                                  d.tag_a, d.tag_b >= 0 ? fmt::format("particle {}", d.tag_b) : fmt::format("wall {}", d.wall),
                                                  d.fraction, d.overlap, settings_.max_overlap),
                          {"move the particles apart (the contact law would throw them out at once)"}});
}

// The run's settings that contradict each other.
void CoupledLoop::check_run_limits() const {
  if (settings_.fluid_min_time_step > settings_.fluid_max_time_step)
    throw ParameterError({"/run/fluid/min_time_step",
                          fmt::format("min_time_step {:.4g} s is above max_time_step {:.4g} s",
                                      settings_.fluid_min_time_step, settings_.fluid_max_time_step),
                          {"allowed: min_time_step <= max_time_step"}});
}

// Each source in turn: its count is checked against the machine's memory before it inserts
// anything, its particles against the box and the walls after.
void CoupledLoop::insert_particles() {
  const double memory = machine_memory();
  for (std::size_t k = 0; k < models_.sources.size(); ++k) {
    const std::string pointer = k < models_.source_pointers.size() ? models_.source_pointers[k] : "";
    try {
      const std::size_t first = state_.particles.size();
      if (const double count = models_.sources[k]->count(); count >= 0)
        check_particle_memory(static_cast<double>(first), count, memory, "");
      models_.sources[k]->insert(state_);
      check_inside_domain(state_.particles, first, state_.particles.size(), state_.domain, "");
      if (k < models_.source_freezes.size() && models_.source_freezes[k]) freeze(first, *models_.source_freezes[k]);
    } catch (const ParameterError& e) {  // a source refusing its parameters: say where it sits
      Diagnostic d = e.diagnostic();
      d.pointer = pointer + d.pointer;
      throw ParameterError(d);
    }
  }
}

void CoupledLoop::check_finite() const {
  const auto& p = state_.particles;
  const std::size_t i = dem::first_non_finite(p);
  if (i == p.size()) return;
  throw RunDiverged(fmt::format(
      "particle {} of {} has a non-finite position or velocity at t = {:.6g} s (DEM step {})\n"
      "  position ({}, {}, {}) m, velocity ({}, {}, {}) m/s\n"
      "  the time step may be too large for the contact stiffness: lower /run/dem/rayleigh_fraction",
      i, p.size(), state_.step.time, state_.step.dem_step, p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i]));
}

void CoupledLoop::check_blow_up() const {
  if (!split_) return check_blow_up_here();
  std::string failure;  // every rank checks its share, then all stop if one fails
  try {
    check_blow_up_here();
  } catch (const RunDiverged& e) {
    failure = e.what();
  }
  agree_on_failure(failure);
}

void CoupledLoop::check_blow_up_here() const {
  check_finite();
  const auto& p = state_.particles;
  const FastestTravel f = fastest_travel(p, steps_.dem);
  if (f.fraction > settings_.max_travel)
    throw RunDiverged(fmt::format(
        "particle {} moves {:.3g} radii in one DEM step, more than /run/check/max_travel_per_step = {:.3g}, at t = {:.6g} s (DEM step {})\n"
        "  its speed {:.4g} m/s, the DEM step {:.4g} s; kinetic energy {:.4g} J\n"
        "  the time step is likely too large for the contact stiffness: lower /run/dem/time_step or /run/dem/rayleigh_fraction",
        f.tag, f.fraction, settings_.max_travel, state_.step.time, state_.step.dem_step, f.speed, steps_.dem,
        total_kinetic_energy(p)));
  if (!neighbours_) return;
  const DeepestOverlap d = deepest_overlap(p, neighbours_->pairs(), neighbours_->wall_pairs(), state_.domain.walls);
  if (d.fraction <= settings_.max_overlap) return;
  const std::string with = d.tag_b >= 0 ? fmt::format("particle {}", d.tag_b) : fmt::format("wall {}", d.wall);
  throw RunDiverged(fmt::format(
      "a contact overlaps by {:.3g} of its radii sum, more than /run/check/max_overlap = {:.3g}, at t = {:.6g} s (DEM step {})\n"
      "  particle {} and {}: overlap {:.4g} m; kinetic energy {:.4g} J\n"
      "  the time step {:.4g} s is likely too large for the contact stiffness: lower /run/dem/time_step or /run/dem/rayleigh_fraction",
      d.fraction, settings_.max_overlap, state_.step.time, state_.step.dem_step, d.tag_a, with, d.overlap,
      total_kinetic_energy(p), steps_.dem));
}

}  // namespace quicksand
