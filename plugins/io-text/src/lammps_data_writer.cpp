#include "lammps_data_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <numbers>

namespace quicksand::io {

LammpsDataWriter::LammpsDataWriter(Parameters& params)
    : file_(params.string("file")), at_end_(params.boolean("at_end")), zero_velocities_(params.boolean("zero_velocities")) {
  if (params.has("keep_below")) keep_below_ = params.number("keep_below");
}

void LammpsDataWriter::initialize(const SimulationState&, const RunContext& run) { files_ = run.files; }

void LammpsDataWriter::finalize(const SimulationState& state) {
  if (at_end_) write(state);
}

void LammpsDataWriter::write(const SimulationState& state) {
  const auto& p = state.particles;
  const auto& box = state.domain.box;
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.motion[i] == ParticleMotion::free && (!keep_below_ || p.z[i] < *keep_below_)) kept.push_back(i);
  // In tag order: the same file whatever the particles' order in memory (reorderings, MPI ranks).
  std::sort(kept.begin(), kept.end(), [&](std::size_t a, std::size_t b) { return p.tag[a] < p.tag[b]; });
  auto wrapped = [&](double v, int k) {
    if (!box.periodic[k]) return v;
    return v - std::floor((v - box.lower[k]) / box.length(k)) * box.length(k);
  };
  // The box along each axis: the domain's where it has one, else the particles' extent (LAMMPS
  // needs lo < hi and every atom inside along non-periodic axes).
  std::array<double, 3> lo = box.lower, hi = box.upper;
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  for (int k = 0; k < 3; ++k) {
    if (box.periodic[k]) continue;
    for (std::size_t i : kept) {
      lo[k] = std::min(lo[k], (*pos[k])[i] - p.radius[i]);
      hi[k] = std::max(hi[k], (*pos[k])[i] + p.radius[i]);
    }
  }
  std::ostringstream out;
  out << fmt::format("quicksand particles at t = {:.9g} s\n\n{} atoms\n1 atom types\n\n", state.step.time, kept.size());
  for (int k = 0; k < 3; ++k) out << fmt::format("{:.17g} {:.17g} {}lo {}hi\n", lo[k], hi[k], "xyz"[k], "xyz"[k]);
  out << "\nAtoms\n\n";
  for (std::size_t n = 0; n < kept.size(); ++n) {
    const std::size_t i = kept[n];
    const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
    out << fmt::format("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", n + 1, 2 * p.radius[i], p.mass[i] / volume,
                       wrapped(p.x[i], 0), wrapped(p.y[i], 1), wrapped(p.z[i], 2));
  }
  out << "\nVelocities\n\n";
  for (std::size_t n = 0; n < kept.size(); ++n) {
    const std::size_t i = kept[n];
    if (zero_velocities_)
      out << fmt::format("{} 0 0 0 0 0 0\n", n + 1);
    else
      out << fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", n + 1, p.vx[i], p.vy[i], p.vz[i], p.wx[i],
                         p.wy[i], p.wz[i]);
  }
  files_->write_file(file_, out.str());  // whole or not at all: a data file cut short would mislead
}

}  // namespace quicksand::io
