#include "progress.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace quicksand::cli {

Progress::Progress(const std::string& mode, double log_every, std::size_t particles)
    : log_every_(log_every), particles_(particles) {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  bar_ = mode == "bar" || (mode == "auto" && terminal);
  log_ = mode == "log" || (mode == "auto" && !terminal);
}

std::string Progress::line(const StepInfo& step, double duration, double elapsed) const {
  const double fraction = duration > 0 ? std::min(1.0, step.time / duration) : 1.0;
  const double steps_per_s = elapsed > 0 ? static_cast<double>(step.dem_step) / elapsed : 0.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  return fmt::format("t = {:.4g} of {:.4g} s ({:5.1f} %), {:.3g} steps/s, {:.3g} particle-steps/s, ETA {:.0f} s",
                     step.time, duration, 100.0 * fraction, steps_per_s,
                     steps_per_s * static_cast<double>(particles_), eta);
}

void Progress::operator()(const StepInfo& step, double duration) {
  if (!bar_ && !log_) return;
  const auto now = Clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const bool last_step = step.time >= duration * (1 - 1e-12);
  if (bar_ && (since_last > 0.1 || last_step)) {
    const double fraction = duration > 0 ? std::min(1.0, step.time / duration) : 1.0;
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r[%s%s] %s", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), line(step, duration, elapsed).c_str());
    std::fflush(stderr);
    last_ = now;
  } else if (log_ && since_last >= log_every_) {
    spdlog::info("{}", line(step, duration, elapsed));
    last_ = now;
  }
}

void Progress::done() {
  if (bar_) std::fprintf(stderr, "\n");
}

}  // namespace quicksand::cli
