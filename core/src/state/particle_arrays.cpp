#include "quicksand/state/particle_arrays.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <type_traits>
#include <cmath>
#include <numbers>
#include <string>

#include "quicksand/parallel/threads.hpp"

namespace quicksand {

namespace {
template <class P, class F>
void for_each_array(P& p, F&& f) {
  for (auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy, &p.fz, &p.tx,
                  &p.ty, &p.tz, &p.rx, &p.ry, &p.rz, &p.turned, &p.radius, &p.mass, &p.inertia, &p.fluid_fx, &p.fluid_fy,
                  &p.fluid_fz, &p.drag_coefficient})
    f(*v);
  f(p.tag);
  f(p.material);
  f(p.motion);
  f(p.body);
}

template <class T>
void apply_order(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::size_t n) {
  std::vector<T> sorted(n);
  for (std::size_t k = 0; k < n; ++k) sorted[k] = v[order[k]];
  std::copy(sorted.begin(), sorted.end(), v.begin());
}
}  // namespace

void ParticleArrays::reserve(std::size_t n) {
  for_each_array(*this, [n](auto& v) { v.reserve(n); });
}

void ParticleArrays::resize_all(std::size_t n) {
  for_each_array(*this, [n](auto& v) { v.resize(n); });
}

void ParticleArrays::add(const ParticleSeed& seed, double density) {
  clear_ghosts();
  const std::size_t i = local_++;
  resize_all(local_);
  const double r = seed.radius;
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  x[i] = seed.position[0];
  y[i] = seed.position[1];
  z[i] = seed.position[2];
  vx[i] = seed.velocity[0];
  vy[i] = seed.velocity[1];
  vz[i] = seed.velocity[2];
  wx[i] = seed.angular_velocity[0];
  wy[i] = seed.angular_velocity[1];
  wz[i] = seed.angular_velocity[2];
  radius[i] = r;
  mass[i] = m;
  inertia[i] = 0.4 * m * r * r;  // solid sphere: I = 2/5 m r^2
  tag[i] = next_tag_++;
  material[i] = seed.material;
  motion[i] = ParticleMotion::free;
  body[i] = -1;
}

// Locals and ghosts are split among the threads separately, as the loops that then add the
// forces split them, so that each thread clears the lines it writes next.
void ParticleArrays::clear_forces() {
  const std::size_t n = local_, g = total() - local_;
  double* __restrict f[6] = {fx.data(), fy.data(), fz.data(), tx.data(), ty.data(), tz.data()};
#pragma omp parallel if (total() >= parallel::threshold())
  {
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i)
      for (auto* component : f) component[i] = 0.0;
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < g; ++k)
      for (auto* component : f) component[n + k] = 0.0;
  }
}

void ParticleArrays::clear_ghosts() {
  resize_all(local_);
  owner.clear();
  ghost_shift.clear();
}

void ParticleArrays::add_ghost(std::size_t i, const std::array<double, 3>& shift) {
  const std::size_t g = x.size();
  resize_all(g + 1);
  owner.push_back(static_cast<std::uint32_t>(i));
  ghost_shift.push_back(shift);
  radius[g] = radius[i];
  mass[g] = mass[i];
  inertia[g] = inertia[i];
  tag[g] = tag[i];
  material[g] = material[i];
  motion[g] = motion[i];
  body[g] = body[i];
  x[g] = x[i] + shift[0];
  y[g] = y[i] + shift[1];
  z[g] = z[i] + shift[2];
}

void ParticleArrays::update_ghosts() {
  const std::size_t n = owner.size();
#pragma omp parallel for schedule(static) if (n >= parallel::threshold())
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t g = local_ + k, i = owner[k];
    x[g] = x[i] + ghost_shift[k][0];
    y[g] = y[i] + ghost_shift[k][1];
    z[g] = z[i] + ghost_shift[k][2];
    vx[g] = vx[i];
    vy[g] = vy[i];
    vz[g] = vz[i];
    wx[g] = wx[i];
    wy[g] = wy[i];
    wz[g] = wz[i];
  }
}

// A particle may own several ghosts (an edge or a corner of the box). Each thread takes the
// owners of one index range and goes through all the ghosts in order, folding those it owns:
// every owner adds its ghosts in ghost order, as the serial loop does, whatever the threads.
void ParticleArrays::fold_ghost_forces() {
  const std::size_t n = owner.size();
  const std::uint32_t* __restrict own = owner.data();
#pragma omp parallel if (n >= parallel::threshold())
  {
    const auto [lo, hi] = parallel::my_share(local_);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t g = local_ + k, i = own[k];
      if (i < lo || i >= hi) continue;
      fx[i] += fx[g];
      fy[i] += fy[g];
      fz[i] += fz[g];
      tx[i] += tx[g];
      ty[i] += ty[g];
      tz[i] += tz[g];
    }
  }
}

namespace {
// Each array's element as a double and back, bit for bit (tags and indices included).
template <class T>
double as_double(T v) {
  if constexpr (std::is_floating_point_v<T>) {
    return v;
  } else {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    return std::bit_cast<double>(bits);
  }
}
template <class T>
T from_double(double d) {
  if constexpr (std::is_floating_point_v<T>) {
    return d;
  } else {
    const auto bits = std::bit_cast<std::uint64_t>(d);
    T v{};
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
}
}  // namespace

std::size_t ParticleArrays::record_size() {
  ParticleArrays p;
  std::size_t n = 0;
  for_each_array(p, [&](auto&) { ++n; });
  return n;
}

void ParticleArrays::pack(std::size_t s, std::vector<double>& out) const {
  for_each_array(*this, [&](const auto& v) { out.push_back(as_double(v[s])); });
}

void ParticleArrays::append_local(const double* record) {
  clear_ghosts();
  const std::size_t i = local_++;
  resize_all(local_);
  std::size_t k = 0;
  for_each_array(*this, [&](auto& v) { v[i] = from_double<typename std::decay_t<decltype(v)>::value_type>(record[k++]); });
}

void ParticleArrays::keep_locals(const std::vector<std::uint8_t>& keep) {
  clear_ghosts();
  std::size_t n = 0;
  for (std::size_t i = 0; i < local_; ++i) {
    if (!keep[i]) continue;
    if (n != i) for_each_array(*this, [&](auto& v) { v[n] = v[i]; });
    ++n;
  }
  local_ = n;
  resize_all(n);
}

void ParticleArrays::add_remote_ghost(const double* record, const std::array<double, 3>& shift) {
  const std::size_t g = x.size();
  resize_all(g + 1);
  std::size_t k = 0;
  for_each_array(*this, [&](auto& v) { v[g] = from_double<typename std::decay_t<decltype(v)>::value_type>(record[k++]); });
  x[g] += shift[0], y[g] += shift[1], z[g] += shift[2];
  fx[g] = fy[g] = fz[g] = tx[g] = ty[g] = tz[g] = 0.0;
  owner.push_back(0);
  ghost_shift.push_back({0, 0, 0});
}

void ParticleArrays::save(io::BinaryWriter& out) const {
  out.value<std::uint64_t>(local_);
  out.value(next_tag_);
  for_each_array(*this, [&](const auto& v) { out.vector(v); });
  out.vector(owner);
  out.vector(ghost_shift);
}

namespace {
[[noreturn]] void damaged(const std::string& what) { throw io::CheckpointError("damaged checkpoint: " + what); }

// Every array as long as x, the ghosts' owners local, motions known, values finite, sizes and
// masses positive, local tags unique and below the next tag.
void check_restored(const ParticleArrays& p, std::uint64_t local, std::uint64_t next_tag) {
  const std::size_t n = p.x.size();
  for_each_array(p, [&](const auto& v) {
    if (v.size() != n) damaged(fmt::format("the particle arrays have {} and {} entries", n, v.size()));
  });
  if (local > n) damaged(fmt::format("{} local particles, but the arrays have {} entries", local, n));
  if (p.owner.size() != n - local || p.ghost_shift.size() != n - local)
    damaged(fmt::format("{} ghosts, but {} owners and {} shifts", n - local, p.owner.size(), p.ghost_shift.size()));
  for (std::size_t k = 0; k < p.owner.size(); ++k)
    if (p.owner[k] >= local) damaged(fmt::format("ghost {} belongs to particle {} of {}", k, p.owner[k], local));
  for (std::size_t i = 0; i < n; ++i)
    if (static_cast<std::uint8_t>(p.motion[i]) > static_cast<std::uint8_t>(ParticleMotion::rigid_body))
      damaged(fmt::format("particle {} has motion {}", i, static_cast<int>(p.motion[i])));
  const std::pair<const char*, const std::vector<double>*> named[] = {
      {"x", &p.x},   {"y", &p.y},   {"z", &p.z},   {"vx", &p.vx}, {"vy", &p.vy}, {"vz", &p.vz}, {"wx", &p.wx},
      {"wy", &p.wy}, {"wz", &p.wz}, {"fx", &p.fx}, {"fy", &p.fy}, {"fz", &p.fz}, {"tx", &p.tx}, {"ty", &p.ty},
      {"tz", &p.tz}, {"rx", &p.rx}, {"ry", &p.ry}, {"rz", &p.rz}, {"turned", &p.turned}, {"fluid_fx", &p.fluid_fx},
      {"fluid_fy", &p.fluid_fy}, {"fluid_fz", &p.fluid_fz}, {"drag_coefficient", &p.drag_coefficient},
      {"radius", &p.radius}, {"mass", &p.mass}, {"inertia", &p.inertia}};
  for (const auto& [name, v] : named)
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite((*v)[i])) damaged(fmt::format("particle {} has {} = {}", i, name, (*v)[i]));
  for (const auto* v : {&p.radius, &p.mass, &p.inertia})
    for (std::size_t i = 0; i < n; ++i)
      if (!((*v)[i] > 0)) damaged(fmt::format("particle {} has a radius, mass or inertia of {} (must be > 0)", i, (*v)[i]));
  std::vector<std::uint64_t> tags(p.tag.begin(), p.tag.begin() + static_cast<std::ptrdiff_t>(local));
  std::sort(tags.begin(), tags.end());
  if (const auto twin = std::adjacent_find(tags.begin(), tags.end()); twin != tags.end())
    damaged(fmt::format("two particles have tag {}", *twin));
  if (!tags.empty() && tags.back() >= next_tag) damaged(fmt::format("tag {} is not below the next tag {}", tags.back(), next_tag));
}
}  // namespace

void ParticleArrays::restore(io::BinaryReader& in) {
  const auto local = in.value<std::uint64_t>();
  const auto next_tag = in.value<std::uint64_t>();
  for_each_array(*this, [&](auto& v) { in.vector(v); });
  in.vector(owner);
  in.vector(ghost_shift);
  check_restored(*this, local, next_tag);
  for (const auto& s : ghost_shift)
    for (const double c : s)
      if (!std::isfinite(c)) damaged(fmt::format("a ghost has a shift of {} m", c));
  local_ = static_cast<std::size_t>(local);
  next_tag_ = next_tag;
}

void ParticleArrays::permute(const std::vector<std::uint32_t>& order) {
  clear_ghosts();
  for_each_array(*this, [&](auto& v) { apply_order(v, order, local_); });
}

}  // namespace quicksand
