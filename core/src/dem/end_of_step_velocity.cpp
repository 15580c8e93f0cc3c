#include "quicksand/dem/end_of_step_velocity.hpp"

#include "quicksand/parallel/threads.hpp"

namespace quicksand::dem {

namespace {
// out[i] = v[i] + (dt/2) (f[i] / inertia[i] + g) for free locals, v[i] for the others. A select
// instead of a branch, so that the loop vectorises. Called inside a parallel region: the locals
// are shared among its threads (static ranges, as the integration shares them).
void estimate_locals(const std::vector<double>& v, const std::vector<double>& f, const std::vector<double>& inertia,
                     double g, double dt, const ParticleArrays& p, std::vector<double>& out) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  const double* __restrict vi = v.data();
  const double* __restrict fi = f.data();
  const double* __restrict mi = inertia.data();
  const ParticleMotion* __restrict motion = p.motion.data();
  double* __restrict o = out.data();
#pragma omp for schedule(static) nowait
  for (std::size_t i = 0; i < n; ++i) {
    const double weight = motion[i] == ParticleMotion::free ? h : 0.0;
    o[i] = vi[i] + weight * (fi[i] / mi[i] + g);
  }
}

// Each ghost takes its owner's value (after every local is estimated).
void copy_to_ghosts(const ParticleArrays& p, std::vector<double>& out) {
  const std::size_t n = p.size(), ghosts = p.total() - n;
  double* __restrict o = out.data();
  const std::uint32_t* __restrict owner = p.owner.data();
#pragma omp for schedule(static) nowait
  for (std::size_t k = 0; k < ghosts; ++k) o[n + k] = o[owner[k]];
}
}  // namespace

// One parallel region for all six components (each region costs a few microseconds to start).
void estimate_end_of_step_velocity(const ParticleArrays& p, const std::array<double, 3>& gravity, double dt,
                                   EndOfStepVelocity& out) {
  std::vector<double>* o[6] = {&out.vx, &out.vy, &out.vz, &out.wx, &out.wy, &out.wz};
  for (auto* component : o) component->resize(p.total());
#pragma omp parallel if (p.total() >= parallel::threshold())
  {
    estimate_locals(p.vx, p.fx, p.mass, gravity[0], dt, p, out.vx);
    estimate_locals(p.vy, p.fy, p.mass, gravity[1], dt, p, out.vy);
    estimate_locals(p.vz, p.fz, p.mass, gravity[2], dt, p, out.vz);
    estimate_locals(p.wx, p.tx, p.inertia, 0.0, dt, p, out.wx);
    estimate_locals(p.wy, p.ty, p.inertia, 0.0, dt, p, out.wy);
    estimate_locals(p.wz, p.tz, p.inertia, 0.0, dt, p, out.wz);
#pragma omp barrier
    for (auto* component : o) copy_to_ghosts(p, *component);
  }
}

}  // namespace quicksand::dem
