#pragma once
#include <cstddef>

#include "quicksand/dem/end_of_step_velocity.hpp"
#include "quicksand/dem/neighbour_list.hpp"
#include "quicksand/family.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// What a contact model acts on in one DEM substep: the particles (locals and ghosts), the
/// candidate pairs from the neighbour list with their history, the walls, and the step.
struct ContactView {
  ParticleArrays& particles;
  const MaterialTable& materials;
  const Domain& domain;
  dem::PairList& pairs;
  dem::WallPairList& wall_pairs;
  double dt;  ///< DEM substep, s: the interval the tangential springs grow over (0 for the forces at t = 0)
  /// The velocities the dashpots see (locals and ghosts, same indices as `particles`): the
  /// end-of-step estimate, or null for the particles' own (half-step) velocities. The tangential
  /// spring grows by the half-step velocity times dt either way.
  const dem::EndOfStepVelocity* dashpot_velocity = nullptr;
};

/// A contact law: adds contact forces and torques (N, N m) of the candidate pairs and the
/// particle-wall contacts to the particles each DEM substep. Ghost forces are added back to their
/// owners by the loop. Normal forces are never attractive (docs/conventions.md).
class ContactModel : public Pluggable {
 public:
  static constexpr Family family = Family::contact_model;
  /// Number of doubles of history the model keeps per contact (0 for history-free laws). A
  /// pair's history is a vector of i relative to j (a tangential spring): the neighbour list
  /// negates it when a rebuild, a reordering or another MPI rank lists the pair the other way round.
  virtual std::size_t history_size() const = 0;
  /// Whether the model needs the neighbour lists at all (false for `none`).
  virtual bool needs_pairs() const { return true; }
  /// Precomputes per-material-pair coefficients, once the materials and particles are known;
  /// called again whenever the material table changes (MaterialTable::version()).
  virtual void initialize(const SimulationState& state) = 0;
  /// Refuses, before the run, what the model cannot do with these materials and particles
  /// (throws ParameterError with a pointer from the case's root). The default accepts all.
  virtual void check(const SimulationState&) const {}
  /// The DEM step the law's own stiffness asks for when the case sets none, s; 0 to leave it to
  /// the materials' Rayleigh time (the default).
  virtual double default_time_step(const SimulationState&) const { return 0; }
  /// The largest DEM step the law is stable with for these particles, s: the loop refuses a
  /// longer one unless /run/dem/allow_unstable_time_step. 0 (the default): the Rayleigh time of
  /// the smallest particle, where the materials have youngs_modulus and poisson_ratio (no bound
  /// where they have not); infinity: no bound (a law without stiffness).
  virtual double max_stable_time_step(const SimulationState&) const { return 0; }
  /// Adds the contact forces of the current configuration.
  virtual void add_forces(ContactView& view) = 0;
};

}  // namespace quicksand
