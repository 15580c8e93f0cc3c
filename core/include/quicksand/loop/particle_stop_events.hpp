#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "quicksand/io/binary_stream.hpp"
#include "quicksand/loop/run_settings.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// The stop criteria on one particle's events (/run/stop/contacts_ended, /run/stop/particle_speed),
/// evaluated after every DEM step. A particle touches something when one of its pairs or wall
/// pairs carries a normal or tangential force from the last force evaluation.
class ParticleStopEvents {
 public:
  explicit ParticleStopEvents(const RunSettings& settings);

  /// Whether any criterion is set (else the loop need not call the others).
  bool active() const { return contacts_tag_ || speed_tag_; }
  /// Refuses tags that no particle has (ParameterError at the criterion's pointer).
  void check(const ParticleArrays& p) const;
  /// Notes whether the watched particle touches something now (call after each force evaluation).
  void observe(const SimulationState& state);
  /// Why the run should stop now ("" when it should not): "contacts ended" (the particle had
  /// touched something and now touches nothing), "particle speed below", "particle speed above".
  std::string reason(const SimulationState& state);

  /// Writes what a restart needs: whether the particle has touched something yet.
  void save(io::BinaryWriter& out) const;
  /// Reads what save() wrote.
  void restore(io::BinaryReader& in);

 private:
  /// Index of the local particle with `tag` (reordering moves it: the last index is tried first).
  std::size_t index_of(const ParticleArrays& p, std::uint64_t tag);
  bool touches(const SimulationState& state, std::size_t i) const;

  std::optional<std::uint64_t> contacts_tag_, speed_tag_;
  std::optional<double> below_, above_;  // m/s
  bool touched_ = false;                 // the contacts_tag_ particle has touched something
  bool touching_ = false;                // ... at the last observe()
  std::size_t hint_ = 0;                 // the last index found
};

}  // namespace quicksand
