#pragma once
#include <array>
#include <vector>

#include "contact_sample.hpp"

namespace quicksand::probes {

/// Adds scale * f_i arm_j to s[i][j]: one contact's (or one particle's) dyad, in N m times scale.
void add_dyad(Tensor3& s, const std::array<double, 3>& f, const std::array<double, 3>& arm,
              double scale = 1.0);

/// Love-Weber average stress of `contacts` in a volume `volume` (m^3, > 0), Pa:
/// sigma_ij = (1/V) sum_c f_i l_j, with f = F_n n + F_t the force on j by i and l = x_j - x_i.
/// Compression positive (repulsive contacts give f parallel to l; docs/conventions.md,
/// docs/theory.md §7.1). Not symmetric in general: sigma_xz (force along x, branch along z) is the
/// one a horizontal plate balances.
Tensor3 love_weber(const std::vector<ContactSample>& contacts, double volume);

/// The invariants of a stress tensor `s` (Pa, compression positive).
struct StressInvariants {
  double mean = 0;     ///< p = tr(s) / 3, Pa
  Tensor3 deviator{};  ///< s - p I (as given: not symmetrised), Pa
  double q = 0;        ///< von Mises sqrt(3/2 s':s') of the symmetric part's deviator, Pa (>= 0)
};

/// p, deviator and q of `s`.
StressInvariants stress_invariants(const Tensor3& s);

/// The symmetric part (s + s^T) / 2.
Tensor3 symmetric_part(const Tensor3& s);

}  // namespace quicksand::probes
