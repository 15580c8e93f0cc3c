#include "mean_speed.hpp"

#include <fmt/format.h>

#include "mean_speed_kernel.hpp"

namespace example_probe {

MeanSpeed::MeanSpeed(quicksand::Parameters& params) : file_name_(params.string("file")) {}

void MeanSpeed::initialize(const quicksand::SimulationState&, const quicksand::RunContext& run) {
  out_ = &run.files->series(file_name_, "time_s,mean_speed_m_per_s,max_speed_m_per_s");
}

void MeanSpeed::sample(const quicksand::SimulationState& state) {
  const Speeds s = speeds_of(state.particles);
  *out_ << fmt::format("{:.9e},{:.17e},{:.17e}\n", state.step.time, s.mean, s.max);
}

void MeanSpeed::finalize() { out_ = nullptr; }

}  // namespace example_probe
