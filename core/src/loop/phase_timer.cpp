#include "quicksand/loop/phase_timer.hpp"

#include <fmt/format.h>

namespace quicksand {

std::string_view phase_name(Phase phase) {
  static constexpr std::string_view names[] = {
      "setup",         "particles_to_grid", "fluid_advance", "controllers", "neighbour_update", "contact_forces",
      "fluid_forces",  "integration",       "probes",        "writers",     "checkpoints",      "finalize"};
  return names[static_cast<std::size_t>(phase)];
}

std::string PhaseTimer::table() const {
  double total = 0;
  for (const auto& s : slots_) total += s.seconds;
  std::string out = fmt::format("{:<18} {:>12} {:>12} {:>8} {:>14}\n", "phase", "calls", "total_s",
                                "share_%", "per_call_us");
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const auto& s = slots_[i];
    out += fmt::format("{:<18} {:>12} {:>12.6f} {:>8.2f} {:>14.3f}\n", phase_name(static_cast<Phase>(i)),
                       s.calls, s.seconds, total > 0 ? 100.0 * s.seconds / total : 0.0,
                       s.calls ? 1e6 * s.seconds / static_cast<double>(s.calls) : 0.0);
  }
  out += fmt::format("{:<18} {:>12} {:>12.6f} {:>8.2f}\n", "total", "", total, 100.0);
  return out;
}

}  // namespace quicksand
