#include "shear_probe.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "quicksand/state/layer_measures.hpp"
#include "plate_lookup.hpp"
#include "quicksand/dem/contact_graph.hpp"
#include "quicksand/state/particle_measures.hpp"

namespace quicksand::shear {

ShearProbe::ShearProbe(Parameters& params)
    : top_name_(params.string("plate")),
      bottom_name_(params.has("bottom") ? params.string("bottom") : ""),
      pressure_choice_(params.string("pressure")),
      file_(params.string("file")),
      detector_(params.number("friction_drop")),
      windows_(params.number("friction_drop")),
      slip_speed_(params.number("slip_speed")),
      after_(params.number("after")) {}

void ShearProbe::check(const SimulationState& state) const {
  plate_index(state.plates, top_name_);
  if (!bottom_name_.empty()) plate_index(state.plates, bottom_name_, "/bottom");
}

void ShearProbe::initialize(const SimulationState& state, const RunContext& run) {
  top_ = plate_index(state.plates, top_name_);
  if (!bottom_name_.empty()) bottom_ = plate_index(state.plates, bottom_name_, "/bottom");
  out_ = &run.files->series(file_, "time_s,tau_Pa,sigma_n_Pa,sigma_c_Pa,p_base_Pa,p_mean_Pa,p_top_Pa,mu_app,mu_c,plate_vx_m_s,plate_vz_m_s,"
                                   "thickness_m,shear_displacement_m,shear_strain,volumetric_strain,kinetic_energy_J,contacts,porosity");
  files_ = run.files;
  events_ = run.events;
}

void ShearProbe::sample(const SimulationState& state) {
  const RigidPlate& plate = state.plates[top_];
  const auto [tau, sigma_n, sigma_c] = plate_stresses(plate);
  const LayerPressures pressures = layer_pressures(state.fluid);
  const double p_base = pressures.base, p_mean = pressures.mean, p_top = pressures.top;
  const double p = pressures.chosen(pressure_choice_);
  const double mu_app = apparent_friction(tau, sigma_n, p);
  const double mu_c = sigma_c != 0 ? tau / sigma_c : 0.0;
  const LayerBounds bounds = layer_bounds(state, top_, bottom_);
  const double h = bounds.height();
  if (first_) h0_ = h, x0_ = plate.displacement[0], first_ = false;
  const double slip = plate.displacement[0] - x0_;
  const KineticEnergy e = kinetic_energy(state.particles);
  const double n = bulk_porosity(state, top_, bounds);
  *out_ << fmt::format("{:.9e},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9e},{:.9e},{:.12e},{:.9e},{:.9e},{:.9e},{:.9e},{},{:.9g}\n",
                      state.step.time, tau, sigma_n, sigma_c, p_base, p_mean, p_top, mu_app, mu_c, plate.velocity[0],
                      plate.velocity[2], h, slip, slip / h0_, -(h - h0_) / h0_, e.translational + e.rotational,
                      dem::touching_contacts(state).size(), n);
  if (state.step.time < after_) return;  // a stage's first transient: no onset yet
  const bool slipped = !slip_ && std::abs(plate.velocity[0]) > slip_speed_;
  if (slipped) slip_ = SlipOnset{state.step.time, p, mu_app};
  const bool dropped = detector_.add(state.step.time, mu_app, p);
  const auto change = windows_.add({state.step.time, mu_app, p, std::abs(plate.velocity[0]), n});
  if (dropped || slipped || change.opened || change.closed) write_failure();
  publish(state.step.time, false);
}

void ShearProbe::publish(double time, bool restored) const {
  if (!events_) return;
  FailureNews news;
  news.time = time;
  news.restored = restored;
  news.candidate_time = windows_.candidate_time().value_or(time);
  const auto all = windows_.all();
  if (!all.empty()) news.first = FailureWindowTimes{all[0].start_time, all[0].detected_time, all[0].end_time, all[0].closed};
  events_->publish(news);
}

namespace {
nlohmann::json window_json(const FailureWindow& w) {
  return {{"start_time_s", w.start_time},       {"end_time_s", w.end_time},
          {"detected_time_s", w.detected_time}, {"mu_app_start", w.start_friction},
          {"mu_app_end", w.end_friction},       {"p_start_Pa", w.start_pressure},
          {"p_end_Pa", w.end_pressure},         {"friction_drop", w.drop},
          {"peak_slip_speed_m_s", w.peak_slip_speed}, {"porosity_min", w.porosity_min},
          {"porosity_max", w.porosity_max},     {"closed", w.closed}};
}
}  // namespace

void ShearProbe::write_failure() const {
  nlohmann::json j;
  if (const auto& onset = detector_.onset()) {
    j = {{"failed", true},
         {"time_s", onset->time},
         {"mu_app_peak", onset->friction},
         {"friction_drop", onset->drop},
         {"p_f_Pa", onset->pressure},
         {"pressure", pressure_choice_}};
  } else {
    j = {{"failed", false}};
  }
  j["pressure"] = pressure_choice_;
  if (slip_)
    j["slip_onset"] = {{"time_s", slip_->time}, {"p_Pa", slip_->pressure}, {"mu_app", slip_->friction}, {"speed_m_s", slip_speed_}};
  else
    j["slip_onset"] = nullptr;
  j["windows"] = nlohmann::json::array();
  for (const auto& w : windows_.all()) j["windows"].push_back(window_json(w));
  files_->write_file("failure.json", j.dump(2) + "\n");
}

// The references (initial thickness and displacement), the friction-drop detector and the slip
// onset: a resumed run reports the same strains and onsets as an uninterrupted one.
void ShearProbe::save(io::BinaryWriter& out) const {
  out.value(h0_), out.value(x0_), out.value<std::uint8_t>(first_);
  detector_.save(out);
  out.value<std::uint8_t>(slip_.has_value());
  if (slip_) out.value(*slip_);
  windows_.save(out);
}

void ShearProbe::restore(io::BinaryReader& in) {
  in.value(h0_), in.value(x0_);
  first_ = in.value<std::uint8_t>() != 0;
  detector_.restore(in);
  slip_.reset();
  if (in.value<std::uint8_t>() != 0) slip_ = in.value<SlipOnset>();
  windows_ = FailureWindowLog(windows_.threshold());
  if (in.remaining() != 0) windows_.restore(in);  // a checkpoint written before the windows existed has none
  publish(0.0, true);  // the triggers learn what the run before the checkpoint saw
}

void ShearProbe::finalize() {
  out_ = nullptr;
  write_failure();
}

}  // namespace quicksand::shear
