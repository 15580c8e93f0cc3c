// The coupled loop's checkpoints: when they are due, what they hold, and how a run resumes
// from one (the format is checkpoint.hpp's; the checks of what is read, checkpoint_checks.hpp).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iterator>
#include <sstream>

#include "checkpoint_checks.hpp"
#include "loop_internal.hpp"
#include "quicksand/errors.hpp"
#include "quicksand/loop/checkpoint.hpp"
#include "quicksand/loop/coupled_loop.hpp"
#include "quicksand/parallel/gathered_state.hpp"

namespace quicksand {

using loop_detail::restore_plates;
using loop_detail::save_plates;
using loop_detail::time_epsilon;

namespace loop_detail {
void save_plates(io::BinaryWriter& out, const std::vector<RigidPlate>& plates) {
  out.value<std::uint64_t>(plates.size());
  for (const auto& p : plates) {
    out.string(p.name);
    out.value(p.mass), out.value(p.area), out.value(p.gravity), out.value(p.axis), out.value(p.velocity);
    out.value(p.displacement), out.value(p.external_force), out.value(p.contact_force), out.value(p.fluid_force);
  }
}

void restore_plates(io::BinaryReader& in, std::vector<RigidPlate>& plates) {
  const RigidPlate q;  // the bytes of one plate without its name's characters
  constexpr std::size_t name_bytes = sizeof(std::uint64_t);
  const std::size_t bytes = name_bytes + sizeof q.mass + sizeof q.area + 1 + sizeof q.axis + 5 * sizeof q.velocity;
  plates.resize(in.count(bytes, "the plate list"));
  for (auto& p : plates) {
    in.string(p.name);
    in.value(p.mass), in.value(p.area);
    p.gravity = in.flag("a plate's 'gravity'");
    in.value(p.axis), in.value(p.velocity);
    in.value(p.displacement), in.value(p.external_force), in.value(p.contact_force), in.value(p.fluid_force);
  }
  check_restored_plates(plates);
}
}  // namespace loop_detail

namespace {

// Writes a checkpoint's bytes with their trailer (length and checksum).
void write_sealed(std::ostream& stream, std::string bytes) {
  seal_checkpoint(bytes);
  stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}
}  // namespace

void CoupledLoop::checkpoint_due() {
  if (!settings_.checkpoint_every || state_.step.time + time_epsilon * steps_.dem < next_checkpoint_) return;
  check_blow_up();  // a checkpoint of a state that has blown up would resume nothing
  ScopedPhase timed(timer_, Phase::checkpoints);
  // The next due time first, so that the checkpoint carries it: a run resumed from it writes its
  // next checkpoint where the uninterrupted run does (it used to write one a fluid step later).
  next_checkpoint_ += *settings_.checkpoint_every;
  write_checkpoint_file();
}

// Every row sampled so far reaches the disk before the checkpoint that resumes after it, and the
// checkpoint appears whole under its name (written under a temporary one, synced, renamed).
void CoupledLoop::write_checkpoint_file() const {
  files_->flush();
  std::ostringstream bytes;
  save_checkpoint(bytes);  // collective over ranks; rank 0 writes it
  if (!state_.comm.is_root()) return;
  files_->write_file(fmt::format("checkpoints/step_{:09d}.qsc", state_.step.dem_step), bytes.str(), true);
}


void CoupledLoop::save_header(io::BinaryWriter& out) const {
  out.value(checkpoint_magic);
  out.value(checkpoint_format_version);
  out.value(settings_.case_fingerprint);
  out.value(state_.step);
  out.value(steps_);
}

void CoupledLoop::save_fluid_tail(io::BinaryWriter& out) const {
  state_.fluid.save(out);
  models_.fluid->save(out);
  out.value(next_audit_);
  out.value(stop_plate_x0_);
}

void CoupledLoop::save_probe_states(io::BinaryWriter& out) const {
  out.value<std::uint64_t>(models_.probes.size());
  for (const auto& p : models_.probes) {
    std::ostringstream bytes;
    io::BinaryWriter blob(bytes);
    p.model->save(blob);
    out.string(p.type);
    out.string(bytes.str());
  }
}

void CoupledLoop::restore_probe_states() {
  for (std::size_t i = 0; i < models_.probes.size(); ++i) {
    auto& p = models_.probes[i];
    if (i >= probe_states_.size() || probe_states_[i].first != p.type) {
      spdlog::warn("{} ({}) was not in the checkpoint at that place: it starts afresh (its references from now)", p.pointer, p.type);
      continue;
    }
    io::BinaryReader blob(probe_states_[i].second);
    p.model->restore(blob);
    pass_failure_news(i, state_.step.time);  // what it saw before the checkpoint
  }
}

// Over ranks, the whole state gathered on rank 0 is written as a serial run's: a checkpoint does
// not depend on the rank count (it resumes on any, or in one process).
void CoupledLoop::save_checkpoint(std::ostream& stream) const {
  const auto whole = split_ ? gathered() : nullptr;
  if (split_ && !whole) return;
  const SimulationState& s = whole ? whole->state : state_;
  std::ostringstream buffer;  // the trailer needs the length and checksum of the whole
  io::BinaryWriter out(buffer);
  save_header(out);
  s.particles.save(out);
  save_plates(out, s.plates);
  out.vector(s.domain.walls);
  out.vector(next_probe_);
  out.vector(next_writer_);
  out.value(next_checkpoint_);
  out.value<std::uint8_t>(neighbours_ ? 1 : 0);
  if (neighbours_ && whole)
    dem::NeighbourList::save_lists(out, whole->lists(*neighbours_));
  else if (neighbours_)
    neighbours_->save(out);
  save_fluid_tail(out);
  save_probe_states(out);
  stop_events_.save(out);
  write_sealed(stream, std::move(buffer).str());
}

void CoupledLoop::save_stage_checkpoint(std::ostream& stream) const {
  const auto whole = split_ ? gathered() : nullptr;
  if (split_ && !whole) return;
  const SimulationState& s = whole ? whole->state : state_;
  std::ostringstream buffer;
  io::BinaryWriter out(buffer);
  save_header(out);
  ParticleArrays particles = s.particles;
  particles.clear_ghosts();
  particles.clear_forces();
  for (auto* v : {&particles.fluid_fx, &particles.fluid_fy, &particles.fluid_fz}) std::fill(v->begin(), v->end(), 0.0);
  particles.save(out);
  save_plates(out, s.plates);
  out.vector(s.domain.walls);
  out.vector(std::vector<double>{});
  out.vector(std::vector<double>{});
  out.value(0.0);
  out.value<std::uint8_t>(neighbours_ ? 1 : 0);
  if (neighbours_ && whole)
    dem::NeighbourList::save_contacts_of(out, s.particles, whole->lists(*neighbours_));
  else if (neighbours_)
    neighbours_->save_contacts(out, state_.particles);
  save_fluid_tail(out);
  out.value<std::uint64_t>(0);  // no probe states: a new stage's probes start afresh
  out.value<std::uint8_t>(0), out.value<std::uint8_t>(0);  // nor its stop events
  write_sealed(stream, std::move(buffer).str());
}

// The whole file is read and its trailer checked before anything is parsed; every part is then
// checked as it is read (counts against the bytes left, indices in range, values finite) and
// nothing may be left over.
void CoupledLoop::restore_checkpoint(std::istream& stream) {
  const std::string file(std::istreambuf_iterator<char>(stream), {});
  io::BinaryReader in(check_checkpoint(file, checkpoint_format_version).state);
  if (in.value<std::uint64_t>() != settings_.case_fingerprint)
    throw io::CheckpointError(
        "the checkpoint was written by a case with other materials, contact model, domain, walls, plates or DEM settings\n"
        "  resume it with the case that wrote it (its resolved.json)");
  in.value(state_.step);
  TimeSteps saved;
  in.value(saved);
  check_restored_steps(state_.step, saved);
  state_.particles.restore(in);
  const std::size_t plates = state_.plates.size(), walls = state_.domain.walls.size();
  restore_plates(in, state_.plates);
  in.vector(state_.domain.walls);
  if (state_.plates.size() != plates || state_.domain.walls.size() != walls)
    throw io::CheckpointError(fmt::format("damaged checkpoint: it has {} plates and {} walls, the case {} and {}",
                                          state_.plates.size(), state_.domain.walls.size(), plates, walls));
  check_restored_particles(state_.particles, state_.materials.size(), plates);
  check_restored_walls(state_.domain.walls, state_.materials.size());
  in.vector(next_probe_);
  in.vector(next_writer_);
  resume_schedules(state_.step.time, saved.dem);
  in.value(next_checkpoint_);
  const bool had_neighbours = in.flag("the neighbour-list flag");
  if (had_neighbours != (neighbours_ != nullptr))
    throw io::CheckpointError("the checkpoint's contact model needs other neighbour lists than this case's");
  if (neighbours_) neighbours_->restore(in, state_.particles.total(), walls);
  const bool fluid_case = state_.fluid.active;
  state_.fluid.restore(in);
  if (state_.fluid.active != fluid_case)
    throw io::CheckpointError("the checkpoint was written with another fluid setting (with or without a fluid solver)");
  check_restored_grid(state_.fluid, plates);
  models_.fluid->restore(in);
  in.value(next_audit_);
  in.value(stop_plate_x0_);
  probe_states_.resize(in.count(2 * sizeof(std::uint64_t), "the probe list"));
  for (auto& [type, bytes] : probe_states_) in.string(type), in.string(bytes);
  stop_events_.restore(in);
  if (in.remaining() != 0)
    throw io::CheckpointError(fmt::format("damaged checkpoint: {} bytes are left after its last part", in.remaining()));
  // The run may be longer than the one that wrote the checkpoint; the steps themselves are equal.
  saved.fluid_steps = steps_.fluid_steps;
  steps_ = saved;
  restored_ = true;
}

}  // namespace quicksand
