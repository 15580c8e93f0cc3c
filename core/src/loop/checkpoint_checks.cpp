#include "checkpoint_checks.hpp"

#include <fmt/format.h>

#include <cmath>

#include "quicksand/io/binary_stream.hpp"

namespace quicksand {

namespace {
[[noreturn]] void damaged(const std::string& what) { throw io::CheckpointError("damaged checkpoint: " + what); }

bool finite(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
}  // namespace

void check_restored_steps(const StepInfo& step, const TimeSteps& steps) {
  if (!std::isfinite(step.time) || step.time < 0) damaged(fmt::format("the time is {} s", step.time));
  if (!(steps.dem > 0) || !std::isfinite(steps.dem) || !(steps.fluid > 0) || !std::isfinite(steps.fluid))
    damaged(fmt::format("the time steps are {} s (DEM) and {} s (fluid); both must be positive and finite", steps.dem,
                        steps.fluid));
  if (steps.substeps < 1 || !(std::abs(static_cast<double>(steps.substeps) * steps.dem - steps.fluid) <= 1e-6 * steps.fluid))
    damaged(fmt::format("{} DEM substeps of {} s do not make its fluid step of {} s", steps.substeps, steps.dem, steps.fluid));
  if (!std::isfinite(steps.skin) || steps.skin < 0) damaged(fmt::format("the neighbour skin is {} m", steps.skin));
}

void check_restored_particles(const ParticleArrays& p, std::size_t materials, std::size_t plates) {
  for (std::size_t i = 0; i < p.total(); ++i) {
    if (p.material[i] < 0 || static_cast<std::size_t>(p.material[i]) >= materials)
      damaged(fmt::format("particle {} has material {}; the case has {} materials", i, p.material[i], materials));
    if (p.body[i] < -1 || (p.body[i] >= 0 && static_cast<std::size_t>(p.body[i]) >= plates))
      damaged(fmt::format("particle {} belongs to plate {}; the checkpoint has {} plates", i, p.body[i], plates));
  }
}

void check_restored_plates(const std::vector<RigidPlate>& plates) {
  for (std::size_t k = 0; k < plates.size(); ++k) {
    const RigidPlate& q = plates[k];
    if (!(q.mass > 0) || !std::isfinite(q.mass) || !std::isfinite(q.area) || q.area < 0)
      damaged(fmt::format("plate '{}' has mass {} kg and area {} m^2", q.name, q.mass, q.area));
    if (!finite(q.velocity) || !finite(q.displacement) || !finite(q.external_force) || !finite(q.contact_force) ||
        !finite(q.fluid_force))
      damaged(fmt::format("plate '{}' has a non-finite velocity, displacement or force", q.name));
    for (const PlateAxis a : q.axis)
      if (a != PlateAxis::free && a != PlateAxis::prescribed)
        damaged(fmt::format("plate '{}' has an axis of kind {}", q.name, static_cast<int>(a)));
  }
}

void check_restored_walls(const std::vector<Wall>& walls, std::size_t materials) {
  for (std::size_t w = 0; w < walls.size(); ++w) {
    if (!finite(walls[w].point) || !finite(walls[w].normal) || !finite(walls[w].velocity))
      damaged(fmt::format("wall {} has a non-finite point, normal or velocity", w));
    if (walls[w].material < 0 || static_cast<std::size_t>(walls[w].material) >= materials)
      damaged(fmt::format("wall {} has material {}; the case has {} materials", w, walls[w].material, materials));
  }
}

void check_restored_grid(const FluidGrid& grid, std::size_t plates) {
  for (const auto& [name, plate] : {std::pair{"bottom", grid.bottom_plate}, std::pair{"top", grid.top_plate}})
    if (plate < -1 || (plate >= 0 && static_cast<std::size_t>(plate) >= plates))
      damaged(fmt::format("the fluid grid's {} follows plate {}; the checkpoint has {} plates", name, plate, plates));
}

}  // namespace quicksand
