#include "quicksand/loop/coupled_loop.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <cmath>
#include <limits>

#include "quicksand/dem/rayleigh_time.hpp"
#include "quicksand/dem/end_of_step_velocity.hpp"
#include "quicksand/dem/rigid_plates.hpp"
#include "quicksand/dem/velocity_verlet.hpp"
#include "quicksand/errors.hpp"
#include "quicksand/fluid/fluid_audit.hpp"
#include "quicksand/fluid/grid_builder.hpp"
#include "loop_internal.hpp"
#include "quicksand/state/particle_measures.hpp"
#include "quicksand/parallel/gathered_state.hpp"

namespace quicksand {

using loop_detail::time_epsilon;

CoupledLoop::CoupledLoop(RunSettings settings, CaseModels models, SimulationState state, RunContext run)
    : settings_(std::move(settings)),
      models_(std::move(models)),
      state_(std::move(state)),
      run_(std::move(run)),
      files_(std::make_unique<io::OutputFiles>(run_.output_dir, !parallel::Communicator::world().is_root())),
      stop_events_(settings_) {
  state_.gravity = settings_.gravity;
  state_.comm = parallel::Communicator::world();
  run_.files = files_.get();
  run_.events = &events_;
}


TimeSteps CoupledLoop::choose_time_steps() const {
  TimeSteps t;
  if (settings_.dem_time_step) {
    t.dem = *settings_.dem_time_step;
  } else {
    const auto& p = state_.particles;
    if (p.size() == 0)
      throw ParameterError({"/run/dem/time_step", "no DEM time step: there are no particles to take it from",
                            {"set /run/dem/time_step, in s"}});
    t.dem = models_.contact->default_time_step(state_);
    if (t.dem <= 0) t.dem = settings_.rayleigh_fraction * smallest_rayleigh_time();
  }
  double fluid = settings_.fluid_time_step.value_or(t.dem);
  const double substeps = std::ceil(fluid / t.dem - time_epsilon);
  if (!(substeps <= settings_.max_steps))  // before the casts below, which would overflow
    throw ParameterError({"/run/fluid/time_step",
                          fmt::format("a fluid step of {:.4g} s holds {:.4g} DEM steps of {:.4g} s, more than /run/check/max_steps = {:.4g}",
                                      fluid, substeps, t.dem, settings_.max_steps),
                          {"choose a fluid step nearer the DEM step"}});
  t.substeps = std::max<std::size_t>(1, static_cast<std::size_t>(substeps));
  t.fluid = fluid;
  t.dem = fluid / static_cast<double>(t.substeps);
  check_stable(t.dem);
  const double steps = settings_.duration / t.dem;
  if (!(steps <= settings_.max_steps))
    throw ParameterError({"/run/duration",
                          fmt::format("the run would take {:.4g} DEM steps ({:.4g} s at {:.4g} s a step), more than /run/check/max_steps = {:.4g}",
                                      steps, settings_.duration, t.dem, settings_.max_steps),
                          {"shorten /run/duration, or raise /run/check/max_steps if you mean it"}});
  t.fluid_steps = static_cast<std::uint64_t>(std::ceil(settings_.duration / t.fluid - time_epsilon));
  return t;
}

double CoupledLoop::smallest_rayleigh_time() const {
  const auto& p = state_.particles;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Material& m = state_.materials[p.material[i]];
    if (!m.has_elasticity())
      throw ParameterError({"/materials/" + m.name, "no DEM time step: the default step is the Rayleigh time, which needs "
                            "youngs_modulus and poisson_ratio",
                            {"give the material youngs_modulus and poisson_ratio, or set /run/dem/time_step, in s"}});
    smallest = std::min(smallest, dem::rayleigh_time(p.radius[i], m.density, m.shear_modulus(), m.poisson_ratio));
  }
  return smallest;
}

double CoupledLoop::choose_skin() const {
  if (settings_.skin) return *settings_.skin;
  const auto& p = state_.particles;
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) sum += 2 * p.radius[i];
  return p.size() ? settings_.skin_fraction * sum / static_cast<double>(p.size()) : 0.0;
}

void CoupledLoop::prepare() {
  ScopedPhase timed(timer_, Phase::setup);
  threads_ = parallel::choose_threads(settings_.threads);
  parallel::use_threads(threads_.threads);
  if (stage_ && !models_.sources.empty())
    throw ParameterError({"/sources", "a stage started from a checkpoint takes its particles from it",
                          {"remove /sources, or start without --from and /run/start"}});
  check_run_limits();
  insert_particles();
  if (stage_)
    load_stage();
  else
    form_plates();
  if (models_.fluid->has_fluid()) {
    if (!state_.domain.grid)
      throw ParameterError({"/grid", "the fluid solver needs a grid, and the case sets none",
                            {"add /grid with cell_size, bottom and top (see docs/cases.md)"}});
    state_.fluid = make_fluid_grid(*state_.domain.grid, state_);
  }
  check_models();
  find_stop_plate();
  stop_events_.check(state_.particles);
  steps_ = choose_time_steps();
  steps_.skin = choose_skin();
  state_.step.dem_dt = steps_.dem;
  state_.step.fluid_dt = steps_.fluid;
  if (models_.contact->needs_pairs()) {
    neighbours_ = std::make_unique<dem::NeighbourList>(
        dem::NeighbourSettings{steps_.skin, models_.contact->history_size(), settings_.reorder_every});
    state_.pairs = &neighbours_->pairs();
    state_.wall_pairs = &neighbours_->wall_pairs();
    try {
      carry_stage_history();
      neighbours_->build(state_.particles, state_.domain);
    } catch (const std::invalid_argument& e) {
      throw ParameterError({"/domain", e.what(), {"enlarge the periodic box or make that axis non-periodic"}});
    }
  }
  check_initial_state();
}

namespace {
// Runs `check`, turning its ParameterError's pointer into one from the case's root.
template <class F>
void checked(const std::string& where, F&& check) {
  try {
    check();
  } catch (const ParameterError& e) {
    Diagnostic d = e.diagnostic();
    d.pointer = where + d.pointer;
    throw ParameterError(d);
  }
}
}  // namespace

void CoupledLoop::find_stop_plate() {
  if (settings_.stop_plate.empty()) {
    if (settings_.stop_slip || settings_.stop_plate_speed || settings_.stop_plate_creep)
      throw ParameterError({"/run/stop", "slip and plate speeds need the plate they watch", {"set /run/stop/plate"}});
    return;
  }
  for (std::size_t k = 0; k < state_.plates.size(); ++k)
    if (state_.plates[k].name == settings_.stop_plate) stop_plate_ = k;
  if (!stop_plate_)
    throw ParameterError({"/run/stop/plate", fmt::format("there is no plate named '{}'", settings_.stop_plate),
                          {"name one of /plates"}});
}

void CoupledLoop::check_models() {
  models_.contact->check(state_);  // its pointers start at the case's root
  for (std::size_t k = 0; k < models_.controllers.size(); ++k)
    checked(models_.controller_pointers[k], [&] { models_.controllers[k]->check(state_); });
  if (models_.fluid->has_fluid()) {
    for (const auto& c : models_.controllers)
      if (c->drives_base_pressure()) state_.fluid.base_pressure_controlled = true;
    checked("/fluid", [&] { models_.fluid->check(state_, *models_.drag); });
  }
  for (const auto& p : models_.probes) checked(p.pointer, [&] { p.model->check(state_); });
  for (const auto& w : models_.writers) checked(w.pointer, [&] { w.model->check(state_); });
  triggers_.setup(models_);
}

void CoupledLoop::update_neighbours() {
  if (!neighbours_) return;
  auto& p = state_.particles;
  ScopedPhase timed(timer_, Phase::neighbour_update);
  bool rebuild = neighbours_->needs_rebuild(p, state_.domain);
  if (split_) rebuild = state_.comm.any(rebuild);  // every rank rebuilds at the same substep
  if (rebuild) neighbours_->build(p, state_.domain);
  if (split_)
    split_->update_ghosts(p);
  else
    p.update_ghosts();
}

void CoupledLoop::contact_forces(const dem::EndOfStepVelocity* dashpot_velocity, double step) {
  if (!neighbours_) return;
  auto& p = state_.particles;
  ScopedPhase timed(timer_, Phase::contact_forces);
  ContactView view{p, state_.materials, state_.domain, neighbours_->pairs(), neighbours_->wall_pairs(), step,
                   dashpot_velocity};
  models_.contact->add_forces(view);
  if (split_)
    split_->fold_ghost_forces(p);
  else
    p.fold_ghost_forces();
  dem::gather_plate_forces(p, state_.plates);
  if (split_) sum_plate_forces();
}

void CoupledLoop::freeze(std::size_t first, const FreezeBox& box) {
  auto& p = state_.particles;
  for (std::size_t i = first; i < p.size(); ++i) {
    if (p.motion[i] != ParticleMotion::free || !centre_inside(p, i, box.lower, box.upper)) continue;
    p.motion[i] = ParticleMotion::frozen;
    p.vx[i] = p.vy[i] = p.vz[i] = p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
  }
}

void CoupledLoop::form_plates() {
  auto& p = state_.particles;
  for (const auto& spec : state_.domain.plates) {
    const auto index = static_cast<std::int32_t>(state_.plates.size());
    RigidPlate plate = spec.plate;
    double members_mass = 0;
    std::size_t members = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] >= 0 || !centre_inside(p, i, spec.lower, spec.upper)) continue;
      p.body[i] = index;
      p.motion[i] = ParticleMotion::rigid_body;
      p.vx[i] = plate.velocity[0], p.vy[i] = plate.velocity[1], p.vz[i] = plate.velocity[2];
      p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
      members_mass += p.mass[i];
      ++members;
    }
    if (members == 0)
      throw ParameterError({fmt::format("/plates/{}/region", index), "no particle lies in the plate's region",
                            {"widen the region, or check where the particles are"}});
    if (plate.mass == 0) plate.mass = members_mass;
    state_.plates.push_back(plate);
  }
}

namespace {
// The grid as built, and a warning for each requested cell edge that was rounded to fit.
void log_fluid_grid(const FluidGrid& g) {
  spdlog::info("{}", describe_grid(g.layout));
  for (const auto& line : grid_rounding_warnings(g.layout)) spdlog::warn("{}", line);
}
}  // namespace

void CoupledLoop::initialize() {
  ScopedPhase timed(timer_, Phase::setup);
  distribute();
  run_.restarted = restored_;
  // A restart's series keep the rows written before the checkpoint (in this folder unless the
  // caller named the earlier run's folder).
  if (restored_ && !files_->resuming())
    files_->resume({state_.step.time, 0.5 * steps_.dem, run_.output_dir});
  if (state_.fluid.active) log_fluid_grid(state_.fluid);
  if (state_.fluid.active && !restored_) {  // the solver's initial fields may depend on the solid
    follow_plates(state_.fluid, state_.plates);
    models_.coupling->particles_to_grid(state_, *models_.drag);
  }
  models_.fluid->initialize(state_, run_, *models_.drag);
  if (state_.fluid.active) open_fluid_audit();
  for (auto& c : models_.controllers) c->initialize(state_, run_);
  if (state_.comm.is_root()) {  // the probes and writers of a run over ranks live on rank 0
    for (auto& p : models_.probes) p.model->initialize(state_, run_);
    if (restored_) restore_probe_states();
    for (auto& w : models_.writers) w.model->initialize(state_, run_);
  }
  models_.contact->initialize(state_);
  materials_version_ = state_.materials.version();
  if (!restored_) {
    // Forces of the initial configuration, for the first half kick (a checkpoint has them); the
    // velocities are those of t = 0 itself, so the dashpots take them as they are, and nothing
    // has moved yet: the tangential springs take no step (dt 0).
    update_neighbours();
    state_.particles.clear_forces();
    contact_forces(nullptr, 0.0);
    if (state_.fluid.active) {
      models_.coupling->compute_fluid_forces(state_);
      dem::add_fluid_forces(state_.particles);
    }
    next_probe_.clear(), next_writer_.clear();
    for (const auto& p : models_.probes) next_probe_.push_back(p.at.empty() ? 0.0 : p.at.front());
    for (const auto& w : models_.writers) next_writer_.push_back(w.at.empty() ? 0.0 : w.at.front());
    stop_events_.observe(state_);  // a contact of the initial configuration counts as touching
    next_checkpoint_ = settings_.checkpoint_every.value_or(0.0);
    if (stop_plate_) stop_plate_x0_ = state_.plates[*stop_plate_].displacement[0];
  }
  sample_due();
}

void CoupledLoop::run(const ProgressCallback& progress) {
  while (!stopped_) {
    const double left = (settings_.duration - state_.step.time) / steps_.dem;  // substeps to the end
    if (left <= time_epsilon) break;
    // The last fluid step ends at the duration (or the first substep after it): no more
    // substeps than are left.
    fluid_step(static_cast<std::size_t>(std::ceil(left - time_epsilon)));
    if (progress) progress(state_.step, settings_.duration);
  }
}

void CoupledLoop::advance(std::uint64_t fluid_steps) {
  steps_.fluid_steps = std::max(steps_.fluid_steps, state_.step.fluid_step + fluid_steps);
  for (std::uint64_t n = 0; n < fluid_steps; ++n) fluid_step(std::numeric_limits<std::size_t>::max());
}

void CoupledLoop::fluid_step(std::size_t most_substeps) {
  const std::size_t substeps = std::min(steps_.substeps, most_substeps);
  const double dt = static_cast<double>(substeps) * steps_.dem;
  state_.step.fluid_dt = dt;
  if (state_.fluid.active) {
    {
      ScopedPhase timed(timer_, Phase::particles_to_grid);
      follow_plates(state_.fluid, state_.plates);
      models_.coupling->particles_to_grid(state_, *models_.drag);
    }
    {
      ScopedPhase timed(timer_, Phase::fluid_advance);
      models_.fluid->advance(state_, dt);
    }
    if (!settings_.fluid_forces_every_substep) {
      ScopedPhase timed(timer_, Phase::fluid_forces);
      models_.coupling->compute_fluid_forces(state_);
    }
  }
  for (std::size_t k = 0; k < substeps; ++k) dem_substep();
  ++state_.step.fluid_step;
  if (state_.fluid.active) {
    fluid_audit_due();
    adapt_fluid_step();
  }
  checkpoint_due();  // at fluid-step boundaries only, where a restart can resume
}

void CoupledLoop::adapt_fluid_step() {
  if (!settings_.fluid_adaptive) return;
  const double proposal = models_.fluid->next_time_step();
  if (!std::isfinite(proposal)) return;
  const double lowest = std::max(settings_.fluid_min_time_step, steps_.dem);
  const double fluid = std::clamp(proposal, lowest, std::max(lowest, settings_.fluid_max_time_step));
  // Rounded up (a step of one substep can grow), but never past max_time_step.
  const auto most = std::max<std::size_t>(1, static_cast<std::size_t>(settings_.fluid_max_time_step / steps_.dem + time_epsilon));
  const auto wanted = static_cast<std::size_t>(std::ceil(fluid / steps_.dem - time_epsilon));
  steps_.substeps = std::clamp<std::size_t>(wanted, 1, most);
  steps_.fluid = static_cast<double>(steps_.substeps) * steps_.dem;
}

void CoupledLoop::open_fluid_audit() {
  audit_ = &files_->series(
      "fluid_audit.csv",
      "time_s,fluid_dt_s,particle_force_x_N,particle_force_y_N,particle_force_z_N,expected_particle_force_z_N,"
      "plate_force_z_N,base_force_N,buoyancy_z_N,deposited_volume_m3,particle_volume_m3,base_pressure_Pa,"
      "top_pressure_Pa,base_inflow_m3_s,base_volume_m3,drag_on_particles_z_N,drag_lost_by_fluid_z_N");
}

void CoupledLoop::fluid_audit_due() {
  if (state_.step.time + time_epsilon * steps_.dem < next_audit_) return;
  const auto whole = split_ ? gathered() : nullptr;
  if (split_ && !whole) {  // rank 0 writes the audit
    while (next_audit_ <= state_.step.time + time_epsilon * steps_.dem) next_audit_ += settings_.fluid_audit_every;
    return;
  }
  const FluidAudit a = audit_fluid(whole ? whole->state : state_);
  *audit_ << fmt::format("{:.9g},{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n",
                        state_.step.time, state_.step.fluid_dt, a.particle_force[0], a.particle_force[1],
                        a.particle_force[2], a.expected_particle_force, a.plate_force, a.base_force, a.buoyancy,
                        a.deposited_volume, a.particle_volume, state_.fluid.base_pressure, state_.fluid.top_pressure,
                        state_.fluid.base_inflow, state_.fluid.base_volume, a.drag_on_particles,
                        a.drag_lost_by_fluid);
  while (next_audit_ <= state_.step.time + time_epsilon * steps_.dem) next_audit_ += settings_.fluid_audit_every;
}

void CoupledLoop::dem_substep() {
  auto& p = state_.particles;
  const double dt = steps_.dem;
  {
    ScopedPhase timed(timer_, Phase::controllers);
    for (auto& c : models_.controllers) c->apply(state_);
    if (state_.materials.version() != materials_version_) {  // a schedule changed a material
      models_.contact->initialize(state_);
      materials_version_ = state_.materials.version();
    }
  }
  {
    ScopedPhase timed(timer_, Phase::integration);
    dem::half_kick(p, state_.gravity, dt);
    dem::plate_half_kick(state_.plates, state_.gravity, dt);
    dem::drift(p, dt);
    dem::plate_drift(p, state_.plates, dt);
    dem::move_walls(state_.domain.walls, dt);
  }
  update_neighbours();
  const dem::EndOfStepVelocity* dashpot_velocity = nullptr;
  if (settings_.dashpot_end_of_step && neighbours_) {
    ScopedPhase timed(timer_, Phase::integration);
    dem::estimate_end_of_step_velocity(p, state_.gravity, dt, end_of_step_);  // from the forces still in p
    if (split_)
      split_->update_ghosts({&end_of_step_.vx, &end_of_step_.vy, &end_of_step_.vz, &end_of_step_.wx, &end_of_step_.wy,
                             &end_of_step_.wz});
    dashpot_velocity = &end_of_step_;
  }
  p.clear_forces();
  contact_forces(dashpot_velocity, dt);
  if (state_.fluid.active) {
    ScopedPhase timed(timer_, Phase::fluid_forces);
    follow_plates(state_.fluid, state_.plates);
    if (settings_.fluid_forces_every_substep) models_.coupling->compute_fluid_forces(state_);
    dem::add_fluid_forces(state_.particles);
  }
  {
    ScopedPhase timed(timer_, Phase::integration);
    dem::half_kick(p, state_.gravity, dt);
    dem::plate_half_kick(state_.plates, state_.gravity, dt);
  }
  ++state_.step.dem_step;
  state_.step.time = static_cast<double>(state_.step.dem_step) * dt;
  // The checks run every check_every steps, at the step that reaches the duration, and when an
  // event stops the run, so that no run ends "completed" with a state that has blown up.
  const bool ends = state_.step.time + time_epsilon * dt >= settings_.duration &&
                    static_cast<double>(state_.step.dem_step - 1) * dt + time_epsilon * dt < settings_.duration;
  const bool due = state_.step.dem_step % settings_.check_every == 0 || ends;
  if (due) {
    check_blow_up();
    if (!stopped_) {
      stop_reason_ = stop_due();
      stopped_ = !stop_reason_.empty();
    }
  }
  event_stop_due();
  if (stopped_ && !due) check_blow_up();
  sample_due();
}

void CoupledLoop::request_stop(std::string reason) {
  if (stopped_) return;
  stopped_ = true;
  stop_reason_ = std::move(reason);
}


std::string CoupledLoop::stop_due() const {
  if (state_.step.time < settings_.stop_after) return "";
  if (at_rest()) return "at rest";
  if (settings_.stop_base_pressure && state_.fluid.active && state_.fluid.base_pressure >= *settings_.stop_base_pressure)
    return "base pressure";
  if (stop_plate_) {
    const RigidPlate& plate = state_.plates[*stop_plate_];
    if (settings_.stop_slip && std::abs(plate.displacement[0] - stop_plate_x0_) >= *settings_.stop_slip) return "slip";
    if (settings_.stop_plate_speed && std::abs(plate.velocity[0]) > *settings_.stop_plate_speed) return "plate speed";
    if (settings_.stop_plate_creep && std::abs(plate.velocity[0]) < *settings_.stop_plate_creep) return "creep settled";
  }
  return "";
}

void CoupledLoop::event_stop_due() {
  if (!stop_events_.active()) return;
  stop_events_.observe(state_);
  if (stopped_ || state_.step.time < settings_.stop_after) return;
  stop_reason_ = stop_events_.reason(state_);
  stopped_ = !stop_reason_.empty();
}

bool CoupledLoop::at_rest() const {
  if (!settings_.stop_kinetic_energy || state_.step.time < settings_.stop_after) return false;
  const KineticEnergy e = kinetic_energy(state_.particles);
  double sums[2] = {e.translational + e.rotational, static_cast<double>(e.particles)};
  state_.comm.sum(sums, 2);  // over the ranks' shares
  return sums[1] > 0 && sums[0] / sums[1] < *settings_.stop_kinetic_energy;
}

void CoupledLoop::finalize(RunEnding ending) {
  if (finalized_) return;
  finalized_ = true;
  if (ending != RunEnding::failed) {
    ScopedPhase timed(timer_, Phase::checkpoints);
    if (settings_.checkpoint_at_end || (ending == RunEnding::interrupted && settings_.checkpoint_every))
      write_checkpoint_file();
    if (settings_.stage_at_end && ending == RunEnding::completed) {
      std::ostringstream bytes;
      save_stage_checkpoint(bytes);  // collective over ranks; rank 0 writes it
      if (state_.comm.is_root()) files_->write_file("checkpoints/stage.qsc", bytes.str(), true);
    }
  }
  ScopedPhase timed(timer_, Phase::finalize);
  const auto whole = split_ && ending != RunEnding::failed ? gathered() : nullptr;  // not collective after a failure
  if (state_.comm.is_root()) {
    for (auto& p : models_.probes) p.model->finalize();
    for (auto& w : models_.writers) w.model->finalize(whole ? whole->state : state_);
  }
  models_.fluid->finalize();
  files_->close();
}

}  // namespace quicksand
