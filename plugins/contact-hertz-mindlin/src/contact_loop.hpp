#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "contact_kernel.hpp"
#include "quicksand/interfaces/contact_model.hpp"

namespace quicksand::contact {

/// Per-material-pair coefficients of type C, symmetric, indexed by the two material indices; a
/// second plane holds a particle of material a against a rigid wall of material b.
template <class C>
class PairTable {
 public:
  void resize(std::size_t materials) {
    n_ = materials;
    table_.assign(2 * n_ * n_, C{});
  }
  C& at(std::size_t a, std::size_t b) { return table_[a * n_ + b]; }
  const C& at(std::size_t a, std::size_t b) const { return table_[a * n_ + b]; }
  /// A particle of material a against a rigid (infinitely stiff) wall of material b.
  C& rigid_wall(std::size_t a, std::size_t b) { return table_[(n_ + a) * n_ + b]; }
  const C& rigid_wall(std::size_t a, std::size_t b) const { return table_[(n_ + a) * n_ + b]; }

 private:
  std::size_t n_ = 0;
  std::vector<C> table_;
};

/// Which rolling-resistance torque a model adds.
enum class Rolling { none, constant_torque };

/// Constant directional rolling torque on i: -mu_r R* F_n w_r/|w_r|, with w_r the relative
/// angular velocity w_i - w_j without its component along n (Ai et al. 2011, model A).
inline void rolling_torque(const double* w_rel, const double* n, double mu_r, double r_eff, double normal_force,
                           double* torque) {
  const double along = w_rel[0] * n[0] + w_rel[1] * n[1] + w_rel[2] * n[2];
  double w[3], m2 = 0;
  for (int k = 0; k < 3; ++k) {
    w[k] = w_rel[k] - along * n[k];
    m2 += w[k] * w[k];
  }
  if (m2 <= 0) return;
  const double scale = -mu_r * r_eff * normal_force / std::sqrt(m2);
  for (int k = 0; k < 3; ++k) torque[k] += scale * w[k];
}

inline void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/// Stores contact k's tangential force (tx, ty, tz) on i, N, and whether it slides: fn > 0 and
/// |F_t| = ft >= (1 - 1e-12) mu fn (N). Called last where the contact is written back: the byte
/// store may alias anything, so nothing is read after it.
template <class Pairs>
inline void record_tangential(Pairs& pairs, std::size_t k, double fn, double ft, double tx, double ty, double tz,
                              double mu) {
  double* t = pairs.tangential_vector.data() + 3 * k;
  t[0] = tx, t[1] = ty, t[2] = tz;
  pairs.sliding[k] = static_cast<std::uint32_t>((fn > 0) & (ft >= (1 - 1e-12) * mu * fn));
}

/// Indices of the candidate pairs [first, last) of `pairs` that touch (centre distance below
/// r_i + r_j), written without a branch per pair into the first (returned) count entries of
/// `out` (last - first entries; the others end up at its back); the history and forces of the
/// pairs that do not touch are reset to zero (written only where they are not zero already).
inline std::size_t screen_range(const ParticleArrays& p, dem::PairList& pairs, std::uint32_t* __restrict out,
                                std::size_t first, std::size_t last) {
  const std::size_t n = last - first, h = pairs.stride;
  const std::uint32_t* __restrict pi = pairs.i.data();
  const std::uint32_t* __restrict pj = pairs.j.data();
  const double *__restrict x = p.x.data(), *__restrict y = p.y.data(), *__restrict z = p.z.data();
  const double* __restrict radius = p.radius.data();
  std::size_t count = 0, apart = n;  // touching from the front, apart from the back
  for (std::size_t k = first; k < last; ++k) {
    const std::uint32_t i = pi[k], j = pj[k];
    const double rx = x[j] - x[i], ry = y[j] - y[i], rz = z[j] - z[i];
    const double reach = radius[i] + radius[j];
    const bool touch = rx * rx + ry * ry + rz * rz < reach * reach;
    // Both slots are written; only the one whose cursor advances is kept.
    out[count] = static_cast<std::uint32_t>(k);
    out[apart - 1] = static_cast<std::uint32_t>(k);
    count += touch;
    apart -= !touch;
  }
  for (std::size_t a = count; a < n; ++a) {  // not touching: forget the history
    const std::size_t k = out[a];
    double* history = pairs.history.data() + k * h;
    bool stale = pairs.normal_force[k] != 0.0 || pairs.tangential_force[k] != 0.0;
    for (std::size_t q = 0; q < h; ++q) stale = stale || history[q] != 0.0;
    if (stale) {
      for (std::size_t q = 0; q < h; ++q) history[q] = 0.0;
      pairs.normal_force[k] = pairs.tangential_force[k] = 0.0;
      record_tangential(pairs, k, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    }
  }
  return count;
}

/// screen_range() over the whole list, into `touching` (grown as needed, never cleared).
inline std::size_t screen_pairs(const ParticleArrays& p, dem::PairList& pairs, std::vector<std::uint32_t>& touching) {
  if (touching.size() < pairs.size()) touching.resize(pairs.size());
  return screen_range(p, pairs, touching.data(), 0, pairs.size());
}

/// One block of touching pairs in structure-of-arrays form: the force pass gathers a block,
/// evaluates it lane by lane in a loop without indirection or branches (which the compiler
/// vectorises), then scatters it. Page-aligned: with the threads' blocks side by side in one
/// vector, a block at another offset within its page ran its arithmetic 45 % slower (stores
/// falsely aliasing loads 4 kB apart), which made one thread of two the straggler.
template <class C>
struct alignas(4096) PairBlock {
  static constexpr std::size_t lanes = 32;
  // gathered: centre offset j - i, radii, masses and whether free (1/0), relative velocity, spins, spring
  double rx[lanes], ry[lanes], rz[lanes], ri[lanes], rj[lanes], mi[lanes], mj[lanes], free_i[lanes], free_j[lanes];
  double vx[lanes], vy[lanes], vz[lanes], wix[lanes], wiy[lanes], wiz[lanes], wjx[lanes], wjy[lanes], wjz[lanes];
  // the same, as the dashpots see them (ContactView::dashpot_velocity)
  double dvx[lanes], dvy[lanes], dvz[lanes], dwix[lanes], dwiy[lanes], dwiz[lanes], dwjx[lanes], dwjy[lanes], dwjz[lanes];
  double s0[lanes], s1[lanes], s2[lanes];
  const C* coefficients[lanes];  // of the pair's two materials
  // evaluated: normal force, |F_t|, force on i, n x F_t, lever arms, normal, R*
  double fn[lanes], ft[lanes], fx[lanes], fy[lanes], fz[lanes], nt0[lanes], nt1[lanes], nt2[lanes];
  double ai[lanes], aj[lanes], n0[lanes], n1[lanes], n2[lanes], r_eff[lanes];
};

/// Evaluates lane `l` of `b` with `kernel` and the coefficients `c` (see add_contact_forces()).
template <class C, class Kernel>
[[gnu::always_inline]] inline void evaluate_lane(PairBlock<C>& b, std::size_t l, double dt, const C& c, Kernel& kernel) {
    const double reach = b.ri[l] + b.rj[l];
    const double d = std::sqrt(b.rx[l] * b.rx[l] + b.ry[l] * b.ry[l] + b.rz[l] * b.rz[l]);
    const double inv_d = 1.0 / d;
    // Effective mass, a particle that is not free counting as infinitely heavy.
    const double mi = b.mi[l], mj = b.mj[l];
    const bool both = b.free_i[l] > 0 && b.free_j[l] > 0;
    const double m_eff = both ? mi * mj / (mi + mj) : (b.free_i[l] > 0 ? mi : mj);
    ContactInput in{reach - d, {b.rx[l] * inv_d, b.ry[l] * inv_d, b.rz[l] * inv_d}, {}, b.ri[l] * b.rj[l] / reach,
                    m_eff, dt, {}};
    const double ai = b.ri[l] - 0.5 * in.overlap, aj = b.rj[l] - 0.5 * in.overlap;
    const double w_sum[3] = {ai * b.wix[l] + aj * b.wjx[l], ai * b.wiy[l] + aj * b.wjy[l], ai * b.wiz[l] + aj * b.wjz[l]};
    double spin[3];
    cross(w_sum, in.normal, spin);
    in.velocity[0] = b.vx[l] + spin[0];
    in.velocity[1] = b.vy[l] + spin[1];
    in.velocity[2] = b.vz[l] + spin[2];
    const double dw_sum[3] = {ai * b.dwix[l] + aj * b.dwjx[l], ai * b.dwiy[l] + aj * b.dwjy[l],
                              ai * b.dwiz[l] + aj * b.dwjz[l]};
    cross(dw_sum, in.normal, spin);
    in.dashpot_velocity[0] = b.dvx[l] + spin[0];
    in.dashpot_velocity[1] = b.dvy[l] + spin[1];
    in.dashpot_velocity[2] = b.dvz[l] + spin[2];
    double spring[3] = {b.s0[l], b.s1[l], b.s2[l]};
    const ContactOutput out = kernel(in, c, spring);
    b.s0[l] = spring[0], b.s1[l] = spring[1], b.s2[l] = spring[2];
    b.fn[l] = out.normal_force;
    b.ft[l] = std::sqrt(out.tangential[0] * out.tangential[0] + out.tangential[1] * out.tangential[1] +
                        out.tangential[2] * out.tangential[2]);
    b.fx[l] = -out.normal_force * in.normal[0] + out.tangential[0];
    b.fy[l] = -out.normal_force * in.normal[1] + out.tangential[1];
    b.fz[l] = -out.normal_force * in.normal[2] + out.tangential[2];
    double nt[3];
    cross(in.normal, out.tangential, nt);  // n x F_t: torque per unit lever arm, same on i and j
    b.nt0[l] = nt[0], b.nt1[l] = nt[1], b.nt2[l] = nt[2];
    b.ai[l] = ai, b.aj[l] = aj;
    b.n0[l] = in.normal[0], b.n1[l] = in.normal[1], b.n2[l] = in.normal[2];
    b.r_eff[l] = in.r_eff;
}

#if defined(__x86_64__) && defined(__GNUC__)
#define QUICKSAND_HAVE_AVX2_PATH 1
/// Evaluates lanes [0, count) of `b`, all with the coefficients `c`, compiled for AVX2 so that
/// the loop runs 4 lanes at a time (the kernels are branch-free). No FMA: every lane computes
/// bit for bit what evaluate_lane() does in the portable code.
template <class C, class Kernel>
[[gnu::target("avx2")]] void evaluate_block(PairBlock<C>& b, std::size_t count, double dt, const C c, Kernel& kernel) {
  for (std::size_t l = 0; l < count; ++l) evaluate_lane(b, l, dt, c, kernel);
}
#else
template <class C, class Kernel>
void evaluate_block(PairBlock<C>& b, std::size_t count, double dt, const C c, Kernel& kernel) {
  for (std::size_t l = 0; l < count; ++l) evaluate_lane(b, l, dt, c, kernel);
}
#endif

/// True when the AVX2 path can run on this processor (decided once, at run time: the plugin
/// itself stays a portable x86-64 build) and the environment variable QUICKSAND_NO_AVX2 is not
/// set (a switch for tests and benchmarks).
inline bool use_avx2_path() {
#ifdef QUICKSAND_HAVE_AVX2_PATH
  static const bool avx2 = __builtin_cpu_supports("avx2") && std::getenv("QUICKSAND_NO_AVX2") == nullptr;
  return avx2;
#else
  return false;
#endif
}

/// Where the dashpots' velocities come from: ContactView::dashpot_velocity, or the particles'.
struct DashpotVelocities {
  const double *vx, *vy, *vz, *wx, *wy, *wz;
};

inline DashpotVelocities dashpot_velocities(const ContactView& view) {
  const auto& p = view.particles;
  const dem::EndOfStepVelocity* e = view.dashpot_velocity;
  if (!e) return {p.vx.data(), p.vy.data(), p.vz.data(), p.wx.data(), p.wy.data(), p.wz.data()};
  return {e->vx.data(), e->vy.data(), e->vz.data(), e->wx.data(), e->wy.data(), e->wz.data()};
}

/// Copies touching pair k of `pairs` into lane l of `b`.
template <class C>
inline void gather_lane(PairBlock<C>& b, std::size_t l, const ParticleArrays& p, const DashpotVelocities& d,
                        const dem::PairList& pairs, const PairTable<C>& table, std::size_t k) {
  const std::size_t i = pairs.i[k], j = pairs.j[k];
  b.dvx[l] = d.vx[i] - d.vx[j], b.dvy[l] = d.vy[i] - d.vy[j], b.dvz[l] = d.vz[i] - d.vz[j];
  b.dwix[l] = d.wx[i], b.dwiy[l] = d.wy[i], b.dwiz[l] = d.wz[i];
  b.dwjx[l] = d.wx[j], b.dwjy[l] = d.wy[j], b.dwjz[l] = d.wz[j];
  b.rx[l] = p.x[j] - p.x[i], b.ry[l] = p.y[j] - p.y[i], b.rz[l] = p.z[j] - p.z[i];
  b.ri[l] = p.radius[i], b.rj[l] = p.radius[j];
  b.mi[l] = p.mass[i], b.mj[l] = p.mass[j];
  b.free_i[l] = p.motion[i] == ParticleMotion::free ? 1.0 : 0.0;
  b.free_j[l] = p.motion[j] == ParticleMotion::free ? 1.0 : 0.0;
  b.vx[l] = p.vx[i] - p.vx[j], b.vy[l] = p.vy[i] - p.vy[j], b.vz[l] = p.vz[i] - p.vz[j];
  b.wix[l] = p.wx[i], b.wiy[l] = p.wy[i], b.wiz[l] = p.wz[i];
  b.wjx[l] = p.wx[j], b.wjy[l] = p.wy[j], b.wjz[l] = p.wz[j];
  const double* history = pairs.history.data() + k * pairs.stride;
  b.s0[l] = history[0], b.s1[l] = history[1], b.s2[l] = history[2];
  b.coefficients[l] = &table.at(p.material[i], p.material[j]);
}

/// What touching pair k gives its two particles, N and N m: the force on i (j receives the
/// opposite) and the torques on i and on j. Both force passes add exactly these numbers, in
/// the pairs' order for each particle, so their sums have the same bits.
struct PairShare {
  double force[3], torque_i[3], torque_j[3];
};

/// A PairShare as each particle adds it: of[0] for i (force, torque), of[1] for j (the force
/// negated: x + (-f) is bitwise x - f).
struct SignedShare {
  double of[2][6] = {};
};

inline SignedShare signed_share(const PairShare& s) {
  return {{{s.force[0], s.force[1], s.force[2], s.torque_i[0], s.torque_i[1], s.torque_i[2]},
           {-s.force[0], -s.force[1], -s.force[2], s.torque_j[0], s.torque_j[1], s.torque_j[2]}}};
}

/// Writes lane l of `b` back to pair k of `pairs` (history, forces, sliding state) and returns
/// what it gives the two particles (with rolling resistance if selected).
template <class C>
inline PairShare store_lane(const PairBlock<C>& b, std::size_t l, dem::PairList& pairs, std::size_t k, Rolling rolling) {
  double* history = pairs.history.data() + k * pairs.stride;
  history[0] = b.s0[l], history[1] = b.s1[l], history[2] = b.s2[l];
  pairs.normal_force[k] = b.fn[l];
  pairs.tangential_force[k] = b.ft[l];
  double roll[3] = {0, 0, 0};
  if (rolling == Rolling::constant_torque) {
    const double w_rel[3] = {b.wix[l] - b.wjx[l], b.wiy[l] - b.wjy[l], b.wiz[l] - b.wjz[l]};
    const double n[3] = {b.n0[l], b.n1[l], b.n2[l]};
    rolling_torque(w_rel, n, b.coefficients[l]->rolling_friction, b.r_eff[l], b.fn[l], roll);
  }
  const PairShare share{{b.fx[l], b.fy[l], b.fz[l]},
                        {b.ai[l] * b.nt0[l] + roll[0], b.ai[l] * b.nt1[l] + roll[1], b.ai[l] * b.nt2[l] + roll[2]},
                        {b.aj[l] * b.nt0[l] - roll[0], b.aj[l] * b.nt1[l] - roll[1], b.aj[l] * b.nt2[l] - roll[2]}};
  record_tangential(pairs, k, b.fn[l], b.ft[l], b.fx[l] + b.fn[l] * b.n0[l], b.fy[l] + b.fn[l] * b.n1[l],
                    b.fz[l] + b.fn[l] * b.n2[l], b.coefficients[l]->friction);
  return share;
}

/// Writes lane l of `b` back: the history and forces of pair k, and its forces and torques on
/// both particles (the serial force pass).
template <class C>
inline void scatter_lane(const PairBlock<C>& b, std::size_t l, ParticleArrays& p, dem::PairList& pairs, std::size_t k,
                         Rolling rolling) {
  const std::size_t i = pairs.i[k], j = pairs.j[k];
  const PairShare s = store_lane(b, l, pairs, k, rolling);
  p.fx[i] += s.force[0], p.fy[i] += s.force[1], p.fz[i] += s.force[2];
  p.fx[j] -= s.force[0], p.fy[j] -= s.force[1], p.fz[j] -= s.force[2];
  p.tx[i] += s.torque_i[0], p.ty[i] += s.torque_i[1], p.tz[i] += s.torque_i[2];
  p.tx[j] += s.torque_j[0], p.ty[j] += s.torque_j[1], p.tz[j] += s.torque_j[2];
}

/// Evaluates gathered lanes [0, count) of `b`: the leading run that shares lane 0's material
/// pair in one vectorised call, the rest lane by lane.
template <class C, class Kernel>
inline void evaluate_gathered(PairBlock<C>& b, std::size_t count, double dt, Kernel& kernel) {
  std::size_t run = 1;  // lanes [0, run) share the first lane's material pair
  while (run < count && b.coefficients[run] == b.coefficients[0]) ++run;
  evaluate_block(b, run, dt, *b.coefficients[0], kernel);  // vectorised
  for (std::size_t l = run; l < count; ++l) evaluate_lane(b, l, dt, *b.coefficients[l], kernel);
}

/// Particle-wall contact k of `view.wall_pairs`: evaluates it and adds its force and torque to
/// its particle (only that particle is written).
template <class C, class Kernel>
inline void add_wall_contact(ContactView& view, const PairTable<C>& table, Rolling rolling, const DashpotVelocities& d,
                             std::size_t k, Kernel& kernel) {
  auto& p = view.particles;
  auto& walls = view.wall_pairs;
  const std::size_t h = walls.stride;
  const std::size_t i = walls.particle[k];
  const Wall& wall = view.domain.walls[walls.wall[k]];
  double* history = walls.history.data() + k * h;
  const double s = (p.x[i] - wall.point[0]) * wall.normal[0] + (p.y[i] - wall.point[1]) * wall.normal[1] +
                   (p.z[i] - wall.point[2]) * wall.normal[2];
  if (s >= p.radius[i]) {
    for (std::size_t q = 0; q < h; ++q) history[q] = 0.0;
    walls.normal_force[k] = walls.tangential_force[k] = 0.0;
    record_tangential(walls, k, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    return;
  }
  ContactInput in{p.radius[i] - s, {-wall.normal[0], -wall.normal[1], -wall.normal[2]}, {}, p.radius[i], p.mass[i],
                  view.dt, {}};
  const double ai = s;  // the contact point lies on the wall plane
  const double w[3] = {ai * p.wx[i], ai * p.wy[i], ai * p.wz[i]};
  double spin[3];
  cross(w, in.normal, spin);
  for (int q = 0; q < 3; ++q) in.velocity[q] = (q == 0 ? p.vx[i] : q == 1 ? p.vy[i] : p.vz[i]) - wall.velocity[q] + spin[q];
  const double dw[3] = {ai * d.wx[i], ai * d.wy[i], ai * d.wz[i]};
  cross(dw, in.normal, spin);
  for (int q = 0; q < 3; ++q)
    in.dashpot_velocity[q] = (q == 0 ? d.vx[i] : q == 1 ? d.vy[i] : d.vz[i]) - wall.velocity[q] + spin[q];
  const std::size_t wall_index = walls.wall[k];
  const bool rigid = wall_index < view.domain.rigid_walls.size() && view.domain.rigid_walls[wall_index] != 0;
  const C& c = rigid ? table.rigid_wall(p.material[i], wall.material) : table.at(p.material[i], wall.material);
  const ContactOutput out = kernel(in, c, history);
  walls.normal_force[k] = out.normal_force;
  walls.tangential_force[k] = std::sqrt(out.tangential[0] * out.tangential[0] + out.tangential[1] * out.tangential[1] +
                                        out.tangential[2] * out.tangential[2]);
  double nt[3];
  cross(in.normal, out.tangential, nt);
  double roll[3] = {0, 0, 0};
  if (rolling == Rolling::constant_torque) {
    const double w_rel[3] = {p.wx[i], p.wy[i], p.wz[i]};
    rolling_torque(w_rel, in.normal, c.rolling_friction, in.r_eff, out.normal_force, roll);
  }
  p.fx[i] += -out.normal_force * in.normal[0] + out.tangential[0];
  p.fy[i] += -out.normal_force * in.normal[1] + out.tangential[1];
  p.fz[i] += -out.normal_force * in.normal[2] + out.tangential[2];
  p.tx[i] += ai * nt[0] + roll[0], p.ty[i] += ai * nt[1] + roll[1], p.tz[i] += ai * nt[2] + roll[2];
  record_tangential(walls, k, out.normal_force, walls.tangential_force[k], out.tangential[0], out.tangential[1],
                    out.tangential[2], c.friction);
}

/// Scratch space of a contact law's force passes, kept between calls (sized on first use).
template <class C>
struct ContactScratch {
  std::vector<std::uint32_t> touching;  ///< indices of the touching candidate pairs, in list order
  PairBlock<C> block;                   ///< the serial pass's block
  std::vector<PairBlock<C>> blocks;     ///< the threaded pass's blocks, one per thread
  std::vector<std::uint32_t> listed;    ///< per thread's share of the pairs: touching first, then the others
  std::vector<std::uint32_t> slot;      ///< per candidate pair: its index in `touching`, or that of the zero share
  std::vector<SignedShare> shares;      ///< per touching pair what it gives its particles, then a zero share
  std::vector<std::size_t> counted;     ///< per thread: touching pairs in its share of the list
  std::vector<std::uint32_t> first_entry, entries;  ///< per particle, its candidate pairs (2k + side)
  std::uint64_t entries_generation = ~std::uint64_t{0};
  std::size_t entries_particles = 0;
  // The split by owner (threaded_contact_loop.hpp), for `owner_threads` threads and this list:
  bool by_owner = false;                 ///< the list is ordered by i, all i local: the split applies
  std::size_t owner_threads = 0;
  std::vector<std::size_t> first_pair;   ///< per thread: its first pair (i in its range of the locals)
  std::vector<std::uint8_t> interior;    ///< per particle: 1 when every partner is in its thread's range or a ghost
  std::vector<std::uint32_t> boundary;   ///< the particles that are not interior (ghosts included), ascending
};

/// The serial force pass of add_contact_forces(): screening, then the touching pairs in list
/// order, each one's forces added to its particles as it is evaluated.
template <class C, class Kernel>
void add_pair_forces_serial(ContactView& view, const PairTable<C>& table, Rolling rolling, ContactScratch<C>& scratch,
                            Kernel& kernel) {
  auto& p = view.particles;
  auto& pairs = view.pairs;
  auto& touching = scratch.touching;
  const std::size_t touching_count = screen_pairs(p, pairs, touching);
  const DashpotVelocities d = dashpot_velocities(view);
  PairBlock<C>& b = scratch.block;
  if (!use_avx2_path()) {
    for (std::size_t t = 0; t < touching_count; ++t) {
      gather_lane(b, 0, p, d, pairs, table, touching[t]);
      evaluate_lane(b, 0, view.dt, *b.coefficients[0], kernel);
      scatter_lane(b, 0, p, pairs, touching[t], rolling);
    }
    return;
  }
  for (std::size_t first = 0; first < touching_count; first += PairBlock<C>::lanes) {
    const std::size_t count = std::min(PairBlock<C>::lanes, touching_count - first);
    for (std::size_t l = 0; l < count; ++l) gather_lane(b, l, p, d, pairs, table, touching[first + l]);
    evaluate_gathered(b, count, view.dt, kernel);
    for (std::size_t l = 0; l < count; ++l) scatter_lane(b, l, p, pairs, touching[first + l], rolling);
  }
}

}  // namespace quicksand::contact
