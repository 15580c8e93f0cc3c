#include "progress.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "quicksand/state/layer_measures.hpp"

namespace quicksand::cli {
namespace {

// The slip criterion's estimate: the distance left over the plate's current x speed.
std::optional<double> slip_time_left(const SimulationState& state, const nlohmann::json& stop) {
  if (!stop.contains("slip") || !stop.contains("plate")) return std::nullopt;
  const auto name = stop["plate"].get<std::string>();
  for (const auto& plate : state.plates) {
    if (plate.name != name) continue;
    const double left = stop["slip"].get<double>() - plate.displacement[0];
    if (plate.velocity[0] > 0 && left > 0) return left / plate.velocity[0];
  }
  return std::nullopt;
}

std::optional<double> pressure_time_left(const SimulationState& state, const nlohmann::json& stop,
                                         std::optional<double> rate) {
  if (!stop.contains("base_pressure") || !rate || *rate <= 0) return std::nullopt;
  const double left = stop["base_pressure"].get<double>() - shear::layer_pressures(state.fluid).base;
  return left > 0 ? std::optional<double>(left / *rate) : std::nullopt;
}

// The stop criteria a case sets ("after" and "plate" qualify them and are not criteria).
int stop_criteria(const nlohmann::json& stop) {
  int n = 0;
  for (const char* key : {"kinetic_energy_per_particle", "plate_speed", "plate_speed_below", "contacts_ended",
                          "particle_speed", "slip", "base_pressure"})
    n += stop.contains(key) ? 1 : 0;
  return n;
}

}  // namespace

TimeLeft simulated_time_left(const SimulationState& state, double duration, const nlohmann::json& stop,
                             std::optional<double> pressure_rate) {
  TimeLeft left{std::max(0.0, duration - state.step.time), "duration", false};
  if (const auto slip = slip_time_left(state, stop); slip && *slip < left.seconds)
    left = {*slip, "slip at the current speed", false};
  if (const auto p = pressure_time_left(state, stop, pressure_rate); p && *p < left.seconds)
    left = {*p, "base pressure at the current rate", false};
  // Another criterion than the one bounding the estimate could end the run first.
  left.may_end_sooner = stop_criteria(stop) > (left.bound == "duration" ? 0 : 1);
  return left;
}

Progress::Progress(const std::string& mode, double log_every, std::size_t particles, nlohmann::json stop)
    : log_every_(log_every), particles_(particles), stop_(std::move(stop)) {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  bar_ = mode == "bar" || (mode == "auto" && terminal);
  log_ = mode == "log" || (mode == "auto" && !terminal);
}

void Progress::observe_pressure(const SimulationState& state) {
  const double t = state.step.time, p = shear::layer_pressures(state.fluid).base;
  if (observed_time_ >= 0 && t > observed_time_) pressure_rate_ = (p - observed_pressure_) / (t - observed_time_);
  observed_time_ = t, observed_pressure_ = p;
}

std::string Progress::line(const SimulationState& state, double duration, double elapsed) {
  const auto& step = state.step;
  const double fraction = duration > 0 ? std::min(1.0, step.time / duration) : 1.0;
  const double steps_per_s = elapsed > 0 ? static_cast<double>(step.dem_step) / elapsed : 0.0;
  observe_pressure(state);
  const auto left = simulated_time_left(state, duration, stop_, pressure_rate_);
  const double simulated = step.time - start_time_;
  const double eta = simulated > 0 ? left.seconds * elapsed / simulated : 0.0;
  return fmt::format("t = {:.4g} of {:.4g} s ({:5.1f} %), {:.3g} steps/s, {:.3g} particle-steps/s, ETA {:.0f} s ({}{})",
                     step.time, duration, 100.0 * fraction, steps_per_s, steps_per_s * static_cast<double>(particles_),
                     eta, left.bound, left.may_end_sooner ? "; a stop criterion may end it sooner" : "");
}

void Progress::operator()(const SimulationState& state, double duration) {
  if (!bar_ && !log_) return;
  if (start_time_ < 0) start_time_ = state.step.time;
  const auto now = Clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const bool last_step = state.step.time >= duration * (1 - 1e-12);
  if (bar_ && (since_last > 0.1 || last_step)) {
    const double fraction = duration > 0 ? std::min(1.0, state.step.time / duration) : 1.0;
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r\033[K[%s%s] %s", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), line(state, duration, elapsed).c_str());
    std::fflush(stderr);
    bar_drawn_ = true;
    last_ = now;
  } else if (log_ && since_last >= log_every_) {
    spdlog::info("{}", line(state, duration, elapsed));
    last_ = now;
  }
}

void Progress::clear() {
  if (!bar_drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  bar_drawn_ = false;
}

void Progress::done() {
  if (bar_drawn_) std::fprintf(stderr, "\n");
  bar_drawn_ = false;
}

}  // namespace quicksand::cli
