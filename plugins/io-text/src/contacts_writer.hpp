#pragma once
#include <fstream>
#include <string>

#include "quicksand/interfaces/writer.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::io {

/// One CSV row per touching contact (particle-particle and particle-wall) at each write, as
/// LIGGGHTS' compute pair/gran/local with dump local (schemas/writer/contacts.schema.json). A
/// contact touches when its last force evaluation gave it a normal or tangential force.
/// Normals point from the first particle to the second (or into the wall); forces act on the
/// first (the second receives the opposite).
class ContactsWriter final : public Writer {
 public:
  explicit ContactsWriter(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void write(const SimulationState& state) override;
  void finalize(const SimulationState&) override { out_ = nullptr; }  // the run closes its files

 private:
  void write_pairs(const SimulationState& state);
  void write_walls(const SimulationState& state);

  std::string file_;
  bool walls_;  // also the particle-wall contacts
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::io
