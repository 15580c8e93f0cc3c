#include "packing_fraction.hpp"

#include <fmt/format.h>

#include <numbers>

#include "quicksand/errors.hpp"
#include "quicksand/state/particle_measures.hpp"

namespace quicksand::probes {

double packing_fraction(const ParticleArrays& p, const Box& domain, const std::array<double, 3>& lower,
                        const std::array<double, 3>& upper) {
  double solid = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (centre_inside(p, i, domain, lower, upper)) solid += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
  return solid / ((upper[0] - lower[0]) * (upper[1] - lower[1]) * (upper[2] - lower[2]));
}

PackingFraction::PackingFraction(Parameters& params) : file_name_(params.string("file")) {
  const auto lo = params.numbers("lower", 3), hi = params.numbers("upper", 3);
  for (int k = 0; k < 3; ++k) {
    lower_[k] = lo[k];
    upper_[k] = hi[k];
    if (!(upper_[k] > lower_[k]))
      throw ParameterError({"/upper", fmt::format("the box is empty along {}: upper {} <= lower {}", "xyz"[k], upper_[k], lower_[k]),
                            {"give upper > lower in every direction"}});
  }
}

void PackingFraction::initialize(const SimulationState&, const RunContext& run) {
  out_ = &run.files->series(file_name_, "time_s,packing_fraction");
}

void PackingFraction::sample(const SimulationState& state) {
  *out_ << fmt::format("{:.9e},{:.6f}\n", state.step.time, packing_fraction(state.particles, state.domain.box, lower_, upper_));
}

void PackingFraction::finalize() { out_ = nullptr; }

}  // namespace quicksand::probes
