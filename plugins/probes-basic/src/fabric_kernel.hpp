#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "contact_sample.hpp"

namespace quicksand::probes {

/// Projected orientation of the unit normal `n` in the plane of axes (u, v) (0 = x, 1 = y,
/// 2 = z): theta = atan2(n_v, n_u), folded into [0, pi) (a contact has no sense), rad. NaN when
/// the projection is shorter than 1e-9 (a normal along the third axis has no projected angle).
double projected_angle(const std::array<double, 3>& n, int u, int v);

/// The second Fourier mode of a planar orientation distribution (Rothenburg & Bathurst 1989).
struct PlanarAnisotropy {
  double a = 0;              ///< 2 sqrt(<cos 2 theta>^2 + <sin 2 theta>^2), in [0, 2]
  double direction = 0;      ///< theta_a = atan2(<sin 2 theta>, <cos 2 theta>) / 2, in [0, pi), rad
  std::size_t contacts = 0;  ///< angles counted (NaN angles and zero weights skipped)
};

/// a and theta_a of the angles `theta` (rad), each weighted by `weight` (>= 0; the weighted mean
/// uses w_k / sum w); an empty `weight` weighs every angle 1. Zero when nothing is counted.
PlanarAnisotropy planar_anisotropy(const std::vector<double>& theta,
                                   const std::vector<double>& weight = {});

/// The strong and weak sub-networks (Radjai et al. 1998): strong when F_n > factor <F_n>.
struct StrongWeak {
  double threshold = 0;                     ///< factor * mean F_n, N
  std::size_t strong = 0, weak = 0;         ///< contacts in each (strong + weak = all)
  double strong_force = 0, weak_force = 0;  ///< summed F_n of each, N
  double strong_contact_share = 0, weak_contact_share = 0;  ///< of the contact count, in [0, 1]
  double strong_force_share = 0, weak_force_share = 0;      ///< of the summed F_n, in [0, 1]
};

/// Splits the normal forces `fn` (N, >= 0) at `factor` (>= 0) times their mean.
StrongWeak strong_weak_split(const std::vector<double>& fn, double factor);

/// The 3-D fabric and force tensors of docs/theory.md §7.3 (Ouadfel & Rothenburg 2001; Guo & Zhao
/// 2013), all symmetric and traceless but phi.
struct FabricTensors {
  Tensor3 phi{};  ///< (1/N) sum n n, trace 1
  Tensor3 ac{};   ///< contact-normal anisotropy (15/2) phi'
  Tensor3 an{};   ///< normal-force anisotropy (15/2) chi_n' / f0
  Tensor3 at{};   ///< tangential-force anisotropy (15/3) sym(chi_t)' / f0
  double f0 = 0;  ///< tr chi_n, the mean normal force of the expansion, N
  /// Signed scalars sign(a : s') sqrt(3/2 a : a), s' the reference deviator (sign +1 when a : s' =
  /// 0).
  double a_c = 0, a_n = 0, a_t = 0;
};

/// The tensors of `contacts`; `deviator` (any units) fixes the scalars' signs: the deviatoric
/// stress of the same contacts, compression positive. Zero for no contacts; a^n and a^t are zero
/// when f0 = 0. Valid (as an expansion) while 1 + a^c : n n > 0 for every contact.
FabricTensors fabric_tensors(const std::vector<ContactSample>& contacts, const Tensor3& deviator);

/// sign(a : s) sqrt(3/2 a : a).
double signed_magnitude(const Tensor3& a, const Tensor3& s);

/// An angular histogram of projected angles over [0, pi), `bins` equal bins, for rose diagrams.
struct AngleHistogram {
  std::vector<double> contacts;  ///< contacts per bin
  std::vector<double> force;     ///< summed F_n per bin, N
  std::vector<double> strong;    ///< contacts per bin with F_n > the strong threshold
};

/// Bins the angles `theta` (rad; NaN skipped) with their normal forces `fn` (N).
AngleHistogram angle_histogram(const std::vector<double>& theta, const std::vector<double>& fn,
                               double strong_threshold, std::size_t bins);

/// The stress-force-fabric estimate of tau/sigma = -sigma_uv / sigma_vv (shear direction u, normal
/// v; compression positive, so that it is probe.shear's tau / sigma'_c for u = x, v = z) from
/// sigma ~ p [I + (2/5) A], A = a^c + a^n + a^t (docs/theory.md §7.3): -(2/5) A_uv / (1 + (2/5)
/// A_vv).
double sff_stress_ratio(const FabricTensors& t, int u, int v);

}  // namespace quicksand::probes
