#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace quicksand {

/// The named phases of the coupled loop, in the order they run.
enum class Phase {
  setup,
  particles_to_grid,
  fluid_advance,
  controllers,
  neighbour_update,
  contact_forces,
  fluid_forces,
  integration,
  probes,
  writers,
  checkpoints,
  finalize,
  count_
};

/// Name of `phase` for the timing table.
std::string_view phase_name(Phase phase);

/// Wall-clock time and call count per phase.
class PhaseTimer {
 public:
  using Clock = std::chrono::steady_clock;
  /// Adds one call of `phase` that started at `start`.
  void add(Phase phase, Clock::time_point start) {
    auto& slot = slots_[static_cast<std::size_t>(phase)];
    slot.seconds += std::chrono::duration<double>(Clock::now() - start).count();
    ++slot.calls;
  }
  /// Total wall time of `phase`, s.
  double seconds(Phase phase) const { return slots_[static_cast<std::size_t>(phase)].seconds; }
  /// Number of calls of `phase`.
  std::uint64_t calls(Phase phase) const { return slots_[static_cast<std::size_t>(phase)].calls; }
  /// The timing table: phase, calls, total s, share of the total, mean per call.
  std::string table() const;

 private:
  struct Slot {
    double seconds = 0;
    std::uint64_t calls = 0;
  };
  std::array<Slot, static_cast<std::size_t>(Phase::count_)> slots_{};
};

/// Times one scope as one call of a phase.
class ScopedPhase {
 public:
  ScopedPhase(PhaseTimer& timer, Phase phase)
      : timer_(timer), phase_(phase), start_(PhaseTimer::Clock::now()) {}
  ~ScopedPhase() { timer_.add(phase_, start_); }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  PhaseTimer& timer_;
  Phase phase_;
  PhaseTimer::Clock::time_point start_;
};

}  // namespace quicksand
