#include "console.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <map>

#include "quicksand/errors.hpp"
#include "quicksand/state/layer_measures.hpp"
#include "quicksand/state/particle_measures.hpp"

namespace quicksand::cli {
namespace {

using Clock = std::chrono::steady_clock;
using Value = std::function<double(const SimulationState&)>;

// Particle-particle pairs of the last force evaluation that touch (F_n > 0).
// Over MPI ranks each sums its share, then over the ranks (every rank prints; rank 0's log shows it).
double touching_pairs(const SimulationState& s) {
  const double here = s.pairs ? static_cast<double>(std::count_if(s.pairs->normal_force.begin(), s.pairs->normal_force.end(),
                                                                   [](double f) { return f > 0; }))
                              : 0.0;
  return s.comm.sum(here);
}

double particle_count(const SimulationState& s) { return s.comm.sum(static_cast<double>(s.particles.size())); }

std::map<std::string, std::pair<std::string, Value>> state_columns() {
  return {
      {"time", {"time_s", [](const SimulationState& s) { return s.step.time; }}},
      {"step", {"step", [](const SimulationState& s) { return static_cast<double>(s.step.dem_step); }}},
      {"ke", {"ke_J", [](const SimulationState& s) {
                const auto k = kinetic_energy(s.particles);
                return s.comm.sum(k.translational + k.rotational);
              }}},
      {"contacts", {"contacts", touching_pairs}},
      {"Z", {"Z", [](const SimulationState& s) {
               const double n = particle_count(s);
               return n > 0 ? 2 * touching_pairs(s) / n : 0.0;
             }}},
      {"p_base", {"p_base_Pa", [](const SimulationState& s) { return shear::layer_pressures(s.fluid).base; }}},
      {"p_mean", {"p_mean_Pa", [](const SimulationState& s) { return shear::layer_pressures(s.fluid).mean; }}},
      {"p_top", {"p_top_Pa", [](const SimulationState& s) { return shear::layer_pressures(s.fluid).top; }}},
  };
}

std::map<std::string, std::pair<std::string, std::function<double(const RigidPlate&, const SimulationState&)>>>
plate_columns() {
  return {
      {"tau", {"tau_Pa", [](const RigidPlate& p, const SimulationState&) { return shear::plate_stresses(p).tau; }}},
      {"sigma_n", {"sigma_n_Pa", [](const RigidPlate& p, const SimulationState&) { return shear::plate_stresses(p).sigma_n; }}},
      {"mu_app", {"mu_app", [](const RigidPlate& p, const SimulationState& s) {
                    const auto st = shear::plate_stresses(p);
                    return shear::apparent_friction(st.tau, st.sigma_n, shear::layer_pressures(s.fluid).mean);
                  }}},
      {"plate_vx", {"plate_vx_m_s", [](const RigidPlate& p, const SimulationState&) { return p.velocity[0]; }}},
      {"plate_vz", {"plate_vz_m_s", [](const RigidPlate& p, const SimulationState&) { return p.velocity[2]; }}},
      {"slip", {"slip_m", [](const RigidPlate& p, const SimulationState&) { return p.displacement[0]; }}},
  };
}

std::optional<std::size_t> plate_index(const SimulationState& state, const std::string& name) {
  for (std::size_t k = 0; k < state.plates.size(); ++k)
    if (state.plates[k].name == name) return k;
  return std::nullopt;
}

Diagnostic needs_plate(std::size_t k, const std::string& column, const std::string& plate) {
  return {fmt::format("/run/output/console/columns/{}", k),
          fmt::format("the console column \"{}\" reads the plate \"{}\", which the case does not have", column, plate),
          {"name an existing plate in /run/output/console/plate, or leave the column out"}};
}

}  // namespace

std::vector<ConsoleColumn> console_columns(const nlohmann::json& names, const SimulationState& state,
                                           const std::string& plate, Clock::time_point start) {
  const auto simple = state_columns();
  const auto of_plate = plate_columns();
  const auto index = plate_index(state, plate);
  std::vector<ConsoleColumn> columns;
  std::vector<Diagnostic> problems;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto name = names[k].get<std::string>();
    if (name == "wall") {
      columns.push_back({"wall_s", [start](const SimulationState&) {
                           return std::chrono::duration<double>(Clock::now() - start).count();
                         }});
    } else if (auto s = simple.find(name); s != simple.end()) {
      columns.push_back({s->second.first, s->second.second, name == "step" || name == "contacts"});
    } else if (auto p = of_plate.find(name); p != of_plate.end()) {
      if (!index) {
        problems.push_back(needs_plate(k, name, plate));
        continue;
      }
      const auto read = p->second.second;
      const std::size_t i = *index;
      columns.push_back({p->second.first, [read, i](const SimulationState& st) { return read(st.plates[i], st); }});
    }
  }
  if (!problems.empty()) throw ConfigError("the case", problems);
  return columns;
}

Console::Console(const nlohmann::json& config, const SimulationState& state)
    : every_(config.value("every", 0.0)) {
  if (every_ > 0)
    columns_ = console_columns(config.at("columns"), state, config.value("plate", std::string("top")), Clock::now());
}

bool Console::due(const SimulationState& state) const {
  if (every_ <= 0) return false;
  if (!first_time_) return true;
  const double next = *first_time_ + static_cast<double>(intervals_ + 1) * every_;
  return state.step.time >= next - 1e-9 * every_;
}

void Console::done(const SimulationState& state) {
  if (every_ > 0 && (!first_time_ || state.step.dem_step != last_step_)) print(state);
}

void Console::print(const SimulationState& state) {
  if (!header_printed_) {
    std::string header;
    for (const auto& c : columns_) header += fmt::format(" {:>13}", c.header);
    spdlog::info("console:{}", header);
    header_printed_ = true;
  }
  std::string line;
  for (const auto& c : columns_) {
    const double v = c.value(state);
    line += c.integer ? fmt::format(" {:>13.0f}", v) : fmt::format(" {:>13.6g}", v);
  }
  spdlog::info("console:{}", line);
  const double t = state.step.time;
  if (!first_time_) first_time_ = t;
  while (*first_time_ + static_cast<double>(intervals_ + 1) * every_ <= t + 1e-9 * every_) ++intervals_;
  last_step_ = state.step.dem_step;
}

}  // namespace quicksand::cli
