#include "fabric_kernel.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace quicksand::probes {

namespace {
constexpr double pi = std::numbers::pi;

double contract(const Tensor3& a, const Tensor3& b) {
  double s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += a[i][j] * b[i][j];
  return s;
}

double quadratic(const Tensor3& a, const std::array<double, 3>& n) {
  double s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += a[i][j] * n[i] * n[j];
  return s;
}

// scale * the deviatoric part of the symmetric part of t.
Tensor3 deviatoric(const Tensor3& t, double scale) {
  Tensor3 d{};
  const double mean = (t[0][0] + t[1][1] + t[2][2]) / 3.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      d[i][j] = scale * (0.5 * (t[i][j] + t[j][i]) - (i == j ? mean : 0.0));
  return d;
}
}  // namespace

double projected_angle(const std::array<double, 3>& n, int u, int v) {
  if (std::hypot(n[u], n[v]) < 1e-9) return std::numeric_limits<double>::quiet_NaN();
  double theta = std::atan2(n[v], n[u]);
  if (theta < 0) theta += pi;
  return theta >= pi ? theta - pi : theta;
}

PlanarAnisotropy planar_anisotropy(const std::vector<double>& theta,
                                   const std::vector<double>& weight) {
  PlanarAnisotropy r;
  double c = 0, s = 0, w_sum = 0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    const double w = weight.empty() ? 1.0 : weight[k];
    if (std::isnan(theta[k]) || w <= 0) continue;
    c += w * std::cos(2 * theta[k]), s += w * std::sin(2 * theta[k]), w_sum += w;
    ++r.contacts;
  }
  if (w_sum <= 0) return r;
  c /= w_sum, s /= w_sum;
  r.a = 2 * std::hypot(c, s);
  r.direction = 0.5 * std::atan2(s, c);
  if (r.direction < 0) r.direction += pi;
  return r;
}

StrongWeak strong_weak_split(const std::vector<double>& fn, double factor) {
  StrongWeak r;
  double total = 0;
  for (double f : fn) total += f;
  r.threshold = fn.empty() ? 0.0 : factor * total / static_cast<double>(fn.size());
  for (double f : fn) {
    if (f > r.threshold)
      ++r.strong, r.strong_force += f;
    else
      ++r.weak, r.weak_force += f;
  }
  const double n = static_cast<double>(fn.size()), sum = r.strong_force + r.weak_force;
  if (n > 0)
    r.strong_contact_share = static_cast<double>(r.strong) / n,
    r.weak_contact_share = static_cast<double>(r.weak) / n;
  if (sum > 0) r.strong_force_share = r.strong_force / sum, r.weak_force_share = r.weak_force / sum;
  return r;
}

double signed_magnitude(const Tensor3& a, const Tensor3& s) {
  const double m = std::sqrt(1.5 * contract(a, a));
  return contract(a, s) < 0 ? -m : m;
}

FabricTensors fabric_tensors(const std::vector<ContactSample>& contacts, const Tensor3& deviator) {
  FabricTensors r;
  if (contacts.empty()) return r;
  const double inv_n = 1.0 / static_cast<double>(contacts.size());
  for (const auto& c : contacts)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.phi[i][j] += inv_n * c.normal[i] * c.normal[j];
  r.ac = deviatoric(r.phi, 7.5);
  Tensor3 chi_n{}, chi_t{};
  for (const auto& c : contacts) {
    const double w = inv_n / (1.0 + quadratic(r.ac, c.normal));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        chi_n[i][j] += w * c.normal_force * c.normal[i] * c.normal[j];
        chi_t[i][j] += w * c.tangential_force[i] * c.normal[j];
      }
  }
  r.f0 = chi_n[0][0] + chi_n[1][1] + chi_n[2][2];
  if (r.f0 > 0) r.an = deviatoric(chi_n, 7.5 / r.f0), r.at = deviatoric(chi_t, 5.0 / r.f0);
  r.a_c = signed_magnitude(r.ac, deviator);
  r.a_n = signed_magnitude(r.an, deviator);
  r.a_t = signed_magnitude(r.at, deviator);
  return r;
}

AngleHistogram angle_histogram(const std::vector<double>& theta, const std::vector<double>& fn,
                               double strong_threshold, std::size_t bins) {
  AngleHistogram h{std::vector<double>(bins, 0.0), std::vector<double>(bins, 0.0),
                   std::vector<double>(bins, 0.0)};
  if (bins == 0) return h;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    if (std::isnan(theta[k])) continue;
    auto b = static_cast<std::size_t>(theta[k] / pi * static_cast<double>(bins));
    if (b >= bins) b = bins - 1;  // theta just below pi rounding up
    h.contacts[b] += 1, h.force[b] += fn[k];
    if (fn[k] > strong_threshold) h.strong[b] += 1;
  }
  return h;
}

double sff_stress_ratio(const FabricTensors& t, int u, int v) {
  const double a_uv =
      0.5 * ((t.ac[u][v] + t.an[u][v] + t.at[u][v]) + (t.ac[v][u] + t.an[v][u] + t.at[v][u]));
  const double a_vv = t.ac[v][v] + t.an[v][v] + t.at[v][v];
  return -0.4 * a_uv / (1.0 + 0.4 * a_vv);
}

}  // namespace quicksand::probes
