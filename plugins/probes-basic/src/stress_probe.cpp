#include "stress_probe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plate_lookup.hpp"  // plugins/shear-cell/src: the plate names as probe.shear reads them
#include "quicksand/errors.hpp"
#include "quicksand/state/layer_measures.hpp"
#include "quicksand/state/particle_measures.hpp"
#include "stress_kernel.hpp"

namespace quicksand::probes {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();

std::array<double, 3> operator-(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

std::array<double, 3> position(const ParticleArrays& p, std::size_t i) {
  return {p.x[i], p.y[i], p.z[i]};
}
}  // namespace

StressProbe::StressProbe(Parameters& params)
    : top_name_(params.has("plate") ? params.string("plate") : ""),
      bottom_name_(params.has("bottom") ? params.string("bottom") : ""),
      kinetic_(params.boolean("kinetic")),
      file_name_(params.string("file")) {
  if (params.has("region")) {
    if (!top_name_.empty())
      throw ParameterError({"/region",
                            "a region and a plate were both given",
                            {"give one: the box, or the plates of the layer"}});
    Parameters box = params.object("region");
    const auto lo = box.numbers("lower", 3), hi = box.numbers("upper", 3);
    box_ = std::array<double, 6>{lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
    for (int k = 0; k < 3; ++k)
      if (hi[k] <= lo[k])
        throw ParameterError(
            {"/region/upper", "the region's upper corner is not above its lower corner", {}});
  }
  if (!bottom_name_.empty() && top_name_.empty())
    throw ParameterError(
        {"/bottom", "a bottom plate without a top plate", {"name the top plate in 'plate'"}});
}

void StressProbe::check(const SimulationState& state) const {
  if (!top_name_.empty()) shear::plate_index(state.plates, top_name_);
  if (!bottom_name_.empty()) shear::plate_index(state.plates, bottom_name_, "/bottom");
}

void StressProbe::initialize(const SimulationState& state, const RunContext& run) {
  if (!top_name_.empty()) top_ = shear::plate_index(state.plates, top_name_);
  if (!bottom_name_.empty()) bottom_ = shear::plate_index(state.plates, bottom_name_, "/bottom");
  out_ = &run.files->series(
      file_name_,
      "time_s,volume_m3,particles,contacts,sigma_xx_Pa,sigma_xy_Pa,sigma_xz_Pa,sigma_yx_Pa,sigma_"
      "yy_Pa,"
      "sigma_yz_Pa,sigma_zx_Pa,sigma_zy_Pa,sigma_zz_Pa,p_Pa,q_Pa,dev_xx_Pa,dev_yy_Pa,dev_zz_Pa,"
      "p_contact_Pa,p_kinetic_Pa");
}

// The layer: shear::layer_bounds (probe.shear's thickness: the fluid grid's bounds, else the
// plates' inner surfaces), over the top plate's area. A box: its own volume. Neither: the domain's box.
StressProbe::Region StressProbe::region(const SimulationState& state) const {
  if (box_) {
    const auto& b = *box_;
    return {{b[0], b[1], b[2]}, {b[3], b[4], b[5]}, (b[3] - b[0]) * (b[4] - b[1]) * (b[5] - b[2])};
  }
  if (!top_) {
    const Box& b = state.domain.box;
    return {b.lower, b.upper, b.length(0) * b.length(1) * b.length(2)};
  }
  const shear::LayerBounds layer = shear::layer_bounds(state, *top_, bottom_);
  const double bottom = layer.bottom, top = layer.top;
  return {{-infinity, -infinity, bottom},
          {infinity, infinity, top},
          state.plates[*top_].area * (top - bottom)};
}

// Sum over the counted particles p of their contacts c: f (on the other body, by p) (x_c - x_p).
// A contact between two counted particles adds f l; one with an uncounted particle, a plate
// member or a wall adds only p's arm (docs/theory.md §7.1).
Tensor3 StressProbe::contact_sum(const SimulationState& state,
                                 const std::vector<std::uint8_t>& counted,
                                 std::size_t& contacts) const {
  Tensor3 s{};
  contacts = 0;
  if (!state.pairs) return s;
  const auto& p = state.particles;
  const auto& pairs = *state.pairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (pairs.normal_force[k] <= 0 && pairs.tangential_force[k] <= 0) continue;
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    const std::uint32_t owner = j < p.size() ? j : p.owner[j - p.size()];
    if (!counted[i] && !counted[owner]) continue;
    const auto xi = position(p, i), xj = position(p, j);  // j's touching image
    const auto l = xj - xi;
    const double d = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    const double lever = p.radius[i] - 0.5 * (p.radius[i] + p.radius[j] - d);
    std::array<double, 3> f{}, xc{};  // force on j by i; contact point
    for (int q = 0; q < 3; ++q) {
      f[q] = pairs.normal_force[k] * l[q] / d - pairs.tangential_vector[3 * k + q];
      xc[q] = xi[q] + lever * l[q] / d;
    }
    if (counted[i]) add_dyad(s, f, xc - xi);
    if (counted[owner]) add_dyad(s, f, xj - xc);  // j's own term: (-f) (x_c - x_j)
    ++contacts;
  }
  if (!state.wall_pairs) return s;
  const auto& walls = *state.wall_pairs;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::size_t i = walls.particle[k];
    if (!counted[i] || (walls.normal_force[k] <= 0 && walls.tangential_force[k] <= 0)) continue;
    const Wall& wall = state.domain.walls[walls.wall[k]];
    const auto xi = position(p, i);
    const double gap = (xi[0] - wall.point[0]) * wall.normal[0] +
                       (xi[1] - wall.point[1]) * wall.normal[1] +
                       (xi[2] - wall.point[2]) * wall.normal[2];
    std::array<double, 3> f{}, arm{};  // force on the wall by i; contact point - centre
    for (int q = 0; q < 3; ++q) {
      f[q] = -walls.normal_force[k] * wall.normal[q] - walls.tangential_vector[3 * k + q];
      arm[q] = -gap * wall.normal[q];
    }
    add_dyad(s, f, arm);
    ++contacts;
  }
  return s;
}

void StressProbe::sample(const SimulationState& state) {
  const auto& p = state.particles;
  const Region r = region(state);
  std::vector<std::uint8_t> counted(p.size(), 0);
  std::size_t particles = 0;
  double mass = 0;
  std::array<double, 3> momentum{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.motion[i] != ParticleMotion::free || !centre_inside(p, i, state.domain.box, r.lower, r.upper))
      continue;
    counted[i] = 1, ++particles;
    mass += p.mass[i], momentum[0] += p.mass[i] * p.vx[i], momentum[1] += p.mass[i] * p.vy[i],
        momentum[2] += p.mass[i] * p.vz[i];
  }
  std::size_t contacts = 0;
  Tensor3 sigma = contact_sum(state, counted, contacts);
  for (auto& row : sigma)
    for (double& v : row) v /= r.volume;
  const double p_contact = (sigma[0][0] + sigma[1][1] + sigma[2][2]) / 3.0;
  Tensor3 kinetic{};
  if (kinetic_ &&
      mass > 0) {  // + (1/V) sum m v' v', v' relative to the counted particles' mean velocity
    const std::array<double, 3> mean = {momentum[0] / mass, momentum[1] / mass, momentum[2] / mass};
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!counted[i]) continue;
      const std::array<double, 3> v = {p.vx[i] - mean[0], p.vy[i] - mean[1], p.vz[i] - mean[2]};
      add_dyad(kinetic, v, v, p.mass[i] / r.volume);
    }
  }
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) sigma[a][b] += kinetic[a][b];
  const StressInvariants inv = stress_invariants(sigma);
  *out_ << fmt::format("{:.9e},{:.9e},{},{}", state.step.time, r.volume, particles, contacts);
  for (const auto& row : sigma)
    for (double v : row) *out_ << fmt::format(",{:.9e}", v);
  *out_ << fmt::format(",{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", inv.mean, inv.q,
                       inv.deviator[0][0], inv.deviator[1][1], inv.deviator[2][2], p_contact,
                       (kinetic[0][0] + kinetic[1][1] + kinetic[2][2]) / 3.0);
}

void StressProbe::finalize() { out_ = nullptr; }

}  // namespace quicksand::probes
