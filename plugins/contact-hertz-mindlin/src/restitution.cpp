#include "restitution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace quicksand::contact {

namespace {
// Scaled so that m* = k = v0 = 1: delta'' = -max(0, delta^(3/2) + alpha delta^(1/4) delta').
double acceleration(double delta, double speed, double alpha) {
  const double d = std::max(delta, 0.0);
  return -std::max(0.0, d * std::sqrt(d) + alpha * std::sqrt(std::sqrt(d)) * speed);
}
}  // namespace

double hertz_rebound(double alpha) {
  // RK4; the dimensionless contact lasts about 3.2, so 2e-4 gives e to ~1e-6.
  const double h = 2e-4;
  double d = 0, v = 1;
  for (int step = 0; step < 1000000; ++step) {
    // Classical RK4 on (delta, delta').
    const double d1 = v, a1 = acceleration(d, v, alpha);
    const double d2 = v + 0.5 * h * a1, a2 = acceleration(d + 0.5 * h * d1, d2, alpha);
    const double d3 = v + 0.5 * h * a2, a3 = acceleration(d + 0.5 * h * d2, d3, alpha);
    const double d4 = v + h * a3, a4 = acceleration(d + h * d3, d4, alpha);
    d += h / 6 * (d1 + 2 * d2 + 2 * d3 + d4);
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    if (d < 0 && v < 0) return -v;
    // Once the clipped force is zero it stays zero: the rebound speed is final.
    if (v < 0 && acceleration(d, v, alpha) == 0.0) return -v;
  }
  return -v;
}

double damping_ratio(double e) {
  if (e <= 0) return 1.0;
  const double log_e = std::abs(std::log(e));
  return log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

double hertz_damping(double e, DampingForm form) {
  const double base = damping_ratio(e);
  switch (form) {
    case DampingForm::tsuji:
      return std::sqrt(5.0) * base;
    case DampingForm::mfix:
      return 2.0 * base;
    case DampingForm::restitution:
      break;
  }
  if (e >= 1.0) return 0.0;
  e = std::max(e, min_true_restitution);  // check() refuses lower values before a run
  // hertz_rebound falls monotonically with alpha: bisect.
  double lo = 0.0, hi = 1.0;
  while (hertz_rebound(hi) > e) hi *= 2;
  for (int it = 0; it < 50 && hi - lo > 1e-7 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_rebound(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace quicksand::contact
