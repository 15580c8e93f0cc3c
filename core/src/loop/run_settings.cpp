#include "quicksand/loop/run_settings.hpp"

#include <nlohmann/json.hpp>

namespace quicksand {

RunSettings RunSettings::from_json(const nlohmann::json& run) {
  RunSettings s;
  s.duration = run.at("duration").get<double>();
  s.threads = run.at("threads").get<std::size_t>();
  const auto& split = run.at("decomposition");
  s.bricks = split.at("bricks").get<std::array<int, 3>>();
  s.split_z = split.at("split_z").get<bool>();
  s.rebalance_above = split.at("rebalance_above").get<double>();
  const auto& dem = run.at("dem");
  if (dem.contains("time_step")) s.dem_time_step = dem["time_step"].get<double>();
  s.rayleigh_fraction = dem.at("rayleigh_fraction").get<double>();
  s.allow_unstable_time_step = dem.at("allow_unstable_time_step").get<bool>();
  if (dem.contains("skin")) s.skin = dem["skin"].get<double>();
  s.skin_fraction = dem.at("skin_fraction").get<double>();
  s.reorder_every = dem.at("reorder_every").get<std::size_t>();
  s.dashpot_end_of_step = dem.at("dashpot_velocity").get<std::string>() == "end_of_step";
  const auto& fluid = run.at("fluid");
  if (fluid.contains("time_step")) s.fluid_time_step = fluid["time_step"].get<double>();
  s.fluid_adaptive = fluid.at("adaptive").get<bool>();
  s.fluid_min_time_step = fluid.at("min_time_step").get<double>();
  s.fluid_max_time_step = fluid.at("max_time_step").get<double>();
  s.fluid_forces_every_substep = fluid.at("force_update").get<std::string>() == "every_substep";
  s.fluid_audit_every = fluid.at("audit_every").get<double>();
  s.gravity = run.at("gravity").get<std::array<double, 3>>();
  const auto& output = run.at("output");
  s.output_every = output.at("every").get<double>();
  s.progress = output.at("progress").get<std::string>();
  s.log_every = output.at("log_every").get<double>();
  s.check_every = run.at("check").at("every_steps").get<std::size_t>();
  s.max_steps = run.at("check").at("max_steps").get<double>();
  s.max_overlap = run.at("check").at("max_overlap").get<double>();
  s.max_travel = run.at("check").at("max_travel_per_step").get<double>();
  const auto& stop = run.at("stop");
  if (stop.contains("kinetic_energy_per_particle")) s.stop_kinetic_energy = stop["kinetic_energy_per_particle"].get<double>();
  s.stop_after = stop.at("after").get<double>();
  if (stop.contains("base_pressure")) s.stop_base_pressure = stop["base_pressure"].get<double>();
  if (stop.contains("plate")) s.stop_plate = stop["plate"].get<std::string>();
  if (stop.contains("slip")) s.stop_slip = stop["slip"].get<double>();
  if (stop.contains("plate_speed")) s.stop_plate_speed = stop["plate_speed"].get<double>();
  if (stop.contains("plate_speed_below")) s.stop_plate_creep = stop["plate_speed_below"].get<double>();
  if (stop.contains("contacts_ended")) s.stop_contacts_ended_tag = stop["contacts_ended"].at("tag").get<std::uint64_t>();
  if (stop.contains("particle_speed")) {
    const auto& speed = stop["particle_speed"];
    s.stop_speed_tag = speed.at("tag").get<std::uint64_t>();
    if (speed.contains("below")) s.stop_speed_below = speed["below"].get<double>();
    if (speed.contains("above")) s.stop_speed_above = speed["above"].get<double>();
  }
  const auto& checkpoint = run.at("checkpoint");
  if (checkpoint.contains("every")) s.checkpoint_every = checkpoint["every"].get<double>();
  s.checkpoint_at_end = checkpoint.at("at_end").get<bool>();
  s.stage_at_end = checkpoint.at("stage_at_end").get<bool>();
  return s;
}

}  // namespace quicksand
