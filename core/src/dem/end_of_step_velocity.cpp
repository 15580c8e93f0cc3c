#include "quicksand/dem/end_of_step_velocity.hpp"

#include "quicksand/parallel/threads.hpp"

namespace quicksand::dem {

namespace {
// out[i] = v[i] + (dt/2) (f[i] / inertia[i] + g) for free locals, v[i] for the others; then each
// ghost takes its owner's value. A select instead of a branch, so that the loop vectorises.
void estimate_component(const std::vector<double>& v, const std::vector<double>& f, const std::vector<double>& inertia,
                        double g, double dt, const ParticleArrays& p, std::vector<double>& out) {
  const std::size_t n = p.size(), total = p.total();
  out.resize(total);
  const double h = 0.5 * dt;
  const double* __restrict vi = v.data();
  const double* __restrict fi = f.data();
  const double* __restrict mi = inertia.data();
  const ParticleMotion* __restrict motion = p.motion.data();
  double* __restrict o = out.data();
#pragma omp parallel for schedule(static) if (n >= parallel::threshold())
  for (std::size_t i = 0; i < n; ++i) {
    const double weight = motion[i] == ParticleMotion::free ? h : 0.0;
    o[i] = vi[i] + weight * (fi[i] / mi[i] + g);
  }
  const std::size_t ghosts = total - n;
#pragma omp parallel for schedule(static) if (ghosts >= parallel::threshold())
  for (std::size_t k = 0; k < ghosts; ++k) o[n + k] = o[p.owner[k]];
}
}  // namespace

void estimate_end_of_step_velocity(const ParticleArrays& p, const std::array<double, 3>& gravity, double dt,
                                   EndOfStepVelocity& out) {
  estimate_component(p.vx, p.fx, p.mass, gravity[0], dt, p, out.vx);
  estimate_component(p.vy, p.fy, p.mass, gravity[1], dt, p, out.vy);
  estimate_component(p.vz, p.fz, p.mass, gravity[2], dt, p, out.vz);
  estimate_component(p.wx, p.tx, p.inertia, 0.0, dt, p, out.wx);
  estimate_component(p.wy, p.ty, p.inertia, 0.0, dt, p, out.wy);
  estimate_component(p.wz, p.tz, p.inertia, 0.0, dt, p, out.wz);
}

}  // namespace quicksand::dem
