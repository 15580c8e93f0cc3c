#include "stress_kernel.hpp"

#include <cmath>

namespace quicksand::probes {

void add_dyad(Tensor3& s, const std::array<double, 3>& f, const std::array<double, 3>& arm,
              double scale) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s[i][j] += scale * f[i] * arm[j];
}

Tensor3 love_weber(const std::vector<ContactSample>& contacts, double volume) {
  Tensor3 s{};
  for (const auto& c : contacts) {
    std::array<double, 3> f{};
    for (int k = 0; k < 3; ++k) f[k] = c.normal_force * c.normal[k] + c.tangential_force[k];
    add_dyad(s, f, c.branch, 1.0 / volume);
  }
  return s;
}

Tensor3 symmetric_part(const Tensor3& s) {
  Tensor3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = 0.5 * (s[i][j] + s[j][i]);
  return m;
}

StressInvariants stress_invariants(const Tensor3& s) {
  StressInvariants r;
  r.mean = (s[0][0] + s[1][1] + s[2][2]) / 3.0;
  r.deviator = s;
  for (int k = 0; k < 3; ++k) r.deviator[k][k] -= r.mean;
  const Tensor3 d = symmetric_part(r.deviator);
  double dd = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) dd += d[i][j] * d[i][j];
  r.q = std::sqrt(1.5 * dd);
  return r;
}

}  // namespace quicksand::probes
