#include "contacts_writer.hpp"

#include <fmt/format.h>

#include <cmath>

namespace quicksand::io {

namespace {
// The columns after the time and the two ids: overlap (m), |F_n| and |F_t| (N), F_t (N), the first
// three history doubles (the tangential spring, m), the unit normal, the contact point (m),
// sliding.
struct Row {
  double overlap = 0, fn = 0, ft = 0;
  const double* tangential = nullptr;  // 3
  double spring[3] = {0, 0, 0};
  double normal[3] = {0, 0, 0}, point[3] = {0, 0, 0};
  int sliding = 0;
};

void copy_spring(const std::vector<double>& history, std::size_t stride, std::size_t k,
                 double* spring) {
  for (std::size_t q = 0; q < 3 && q < stride; ++q) spring[q] = history[k * stride + q];
}

std::string format_row(const Row& r) {
  return fmt::format(
      "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:."
      "17g},"
      "{:.17g},{:.17g},{:.17g},{}\n",
      r.overlap, r.fn, r.ft, r.tangential[0], r.tangential[1], r.tangential[2], r.spring[0],
      r.spring[1], r.spring[2], r.normal[0], r.normal[1], r.normal[2], r.point[0], r.point[1],
      r.point[2], r.sliding);
}
}  // namespace

ContactsWriter::ContactsWriter(Parameters& params)
    : file_(params.string("file")), walls_(params.boolean("walls")) {}

void ContactsWriter::initialize(const SimulationState&, const RunContext& run) {
  out_ = &run.files->series(file_, "time_s,tag_i,tag_j,wall,overlap_m,normal_force_N,tangential_force_N,ft_x_N,ft_y_N,ft_z_"
          "N,spring_x_m,spring_y_m,"
          "spring_z_m,normal_x,normal_y,normal_z,contact_x_m,contact_y_m,contact_z_m,sliding");
}

void ContactsWriter::write(const SimulationState& state) {
  if (!state.pairs) return;  // contact.none: no contacts
  write_pairs(state);
  if (walls_) write_walls(state);
}

// The contact point lies on the line of centres, r_i - delta/2 from i's centre.
void ContactsWriter::write_pairs(const SimulationState& state) {
  const auto& p = state.particles;
  const auto& pairs = *state.pairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (pairs.normal_force[k] <= 0 && pairs.tangential_force[k] <= 0) continue;  // not touching
    const std::size_t i = pairs.i[k], j = pairs.j[k];
    const double r[3] = {p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]};
    const double d = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    Row row;
    row.overlap = p.radius[i] + p.radius[j] - d;
    row.fn = pairs.normal_force[k], row.ft = pairs.tangential_force[k];
    row.tangential = pairs.tangential_vector.data() + 3 * k;
    copy_spring(pairs.history, pairs.stride, k, row.spring);
    const double centre[3] = {p.x[i], p.y[i], p.z[i]}, lever = p.radius[i] - 0.5 * row.overlap;
    for (int q = 0; q < 3; ++q) {
      row.normal[q] = r[q] / d;
      row.point[q] = centre[q] + lever * row.normal[q];
    }
    row.sliding = pairs.sliding[k];
    *out_ << fmt::format("{:.13g},{},{},-1,", state.step.time, p.tag[i], p.tag[j])
         << format_row(row);
  }
}

// The contact point is the particle centre's projection onto the wall plane.
void ContactsWriter::write_walls(const SimulationState& state) {
  const auto& p = state.particles;
  const auto& walls = *state.wall_pairs;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    if (walls.normal_force[k] <= 0 && walls.tangential_force[k] <= 0) continue;
    const std::size_t i = walls.particle[k];
    const Wall& wall = state.domain.walls[walls.wall[k]];
    const double centre[3] = {p.x[i], p.y[i], p.z[i]};
    double s = 0;
    for (int q = 0; q < 3; ++q) s += (centre[q] - wall.point[q]) * wall.normal[q];
    Row row;
    row.overlap = p.radius[i] - s;
    row.fn = walls.normal_force[k], row.ft = walls.tangential_force[k];
    row.tangential = walls.tangential_vector.data() + 3 * k;
    copy_spring(walls.history, walls.stride, k, row.spring);
    for (int q = 0; q < 3; ++q) {
      row.normal[q] = -wall.normal[q];
      row.point[q] = centre[q] - s * wall.normal[q];
    }
    row.sliding = walls.sliding[k];
    *out_ << fmt::format("{:.13g},{},-1,{},", state.step.time, p.tag[i], walls.wall[k])
         << format_row(row);
  }
}

}  // namespace quicksand::io
