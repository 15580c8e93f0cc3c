// A stage started from another run's checkpoint (--from): its particles, plates and contact
// history carry over, the case's plates take their new motion and loads.
#include <fmt/format.h>

#include <algorithm>

#include "checkpoint_checks.hpp"
#include "loop_internal.hpp"
#include "quicksand/loop/checkpoint.hpp"
#include "quicksand/loop/coupled_loop.hpp"

namespace quicksand {

using loop_detail::restore_plates;

// The particles and plates of a stage checkpoint (the format of save_checkpoint()); each plate
// the case names takes the case's motion, loads and area; the rest of the file is read by
// carry_stage_history().
void CoupledLoop::load_stage() {
  const std::string_view bytes = check_checkpoint(stage_->checkpoint, oldest_stage_format_version).state;
  io::BinaryReader in(bytes);
  in.value<std::uint64_t>();  // another case's fingerprint: a new stage may change its physics
  StepInfo step;
  TimeSteps steps;
  in.value(step), in.value(steps);
  state_.particles.restore(in);
  std::vector<RigidPlate> plates;
  restore_plates(in, plates);
  check_restored_particles(state_.particles, state_.materials.size(), plates.size());
  std::vector<Wall> walls;
  std::vector<double> next;
  in.vector(walls), in.vector(next), in.vector(next);
  in.value<double>();
  stage_has_neighbours_ = in.flag("the neighbour-list flag");
  stage_rest_ = bytes.substr(in.offset());
  stage_walls_ = walls.size();
  for (const auto& spec : state_.domain.plates) {
    auto it = std::find_if(plates.begin(), plates.end(), [&](const RigidPlate& p) { return p.name == spec.plate.name; });
    if (it == plates.end())
      throw io::CheckpointError(fmt::format("the checkpoint has no plate named '{}'", spec.plate.name));
    it->axis = spec.plate.axis, it->external_force = spec.plate.external_force, it->gravity = spec.plate.gravity;
    it->area = spec.plate.area;
    if (spec.plate.mass > 0) it->mass = spec.plate.mass;
    for (int k = 0; k < 3; ++k)
      if (spec.plate.axis[k] == PlateAxis::prescribed) it->velocity[k] = spec.plate.velocity[k];
  }
  auto& p = state_.particles;
  if (stage_->reset_rotation)
    for (auto* v : {&p.rx, &p.ry, &p.rz, &p.turned}) std::fill(v->begin(), v->end(), 0.0);
  for (auto& plate : plates) {
    if (stage_->reset_shear) plate.displacement[0] = 0;
    for (int k = 0; k < 3; ++k)  // members move with their plate's (new) velocity
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.body[i] >= 0 && &plates[static_cast<std::size_t>(p.body[i])] == &plate)
          (k == 0 ? p.vx : k == 1 ? p.vy : p.vz)[i] = plate.velocity[k];
  }
  state_.plates = std::move(plates);
}

// The stage checkpoint's neighbour lists, so that the first build carries their contact history
// over by particle tags; then its fluid pressure and velocity where the grids agree.
void CoupledLoop::carry_stage_history() {
  if (!stage_ || !stage_has_neighbours_) return;
  io::BinaryReader in(stage_rest_);
  neighbours_->restore(in, state_.particles.total(), stage_walls_);
  if (neighbours_->pairs().history.size() != neighbours_->pairs().size() * models_.contact->history_size())
    throw io::CheckpointError("the checkpoint's contact model keeps another history than this case's");
  FluidGrid saved;
  saved.restore(in);
  if (state_.fluid.active && saved.active && saved.cells == state_.fluid.cells) {
    state_.fluid.pressure = saved.pressure;
    state_.fluid.fluid_vx = saved.fluid_vx, state_.fluid.fluid_vy = saved.fluid_vy, state_.fluid.fluid_vz = saved.fluid_vz;
  }
}

}  // namespace quicksand
