#include "mohr_coulomb.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace quicksand::cli::study {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  return cells;
}
}  // namespace

SteadyState steady_state(const std::filesystem::path& shear_csv) {
  std::ifstream in(shear_csv);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("no " + shear_csv.string());
  const auto header = split(line);
  auto column = [&](const std::string& name) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    throw std::runtime_error(shear_csv.string() + " has no column " + name);
  };
  const std::size_t tau = column("tau_Pa"), sigma = column("sigma_n_Pa"), strain = column("shear_strain");
  std::vector<double> taus, sigmas;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    if (cells.size() < header.size() || !(std::stod(cells[strain]) > 0)) continue;
    taus.push_back(std::stod(cells[tau]));
    sigmas.push_back(std::stod(cells[sigma]));
  }
  SteadyState s;
  const std::size_t first = taus.size() / 2;
  s.samples = taus.size() - first;
  if (s.samples == 0) throw std::runtime_error(shear_csv.string() + ": no sheared samples");
  for (std::size_t k = first; k < taus.size(); ++k) s.tau += taus[k], s.sigma_n += sigmas[k];
  s.tau /= static_cast<double>(s.samples), s.sigma_n /= static_cast<double>(s.samples);
  for (std::size_t k = first; k < taus.size(); ++k) s.tau_sd += (taus[k] - s.tau) * (taus[k] - s.tau);
  s.tau_sd = s.samples > 1 ? std::sqrt(s.tau_sd / static_cast<double>(s.samples - 1)) : 0.0;
  return s;
}

MohrCoulomb fit_mohr_coulomb(const std::vector<double>& sigma_n, const std::vector<double>& tau) {
  const std::size_t n = sigma_n.size();
  if (n < 2 || tau.size() != n) throw std::invalid_argument("a Mohr-Coulomb fit needs two or more (sigma_n, tau) points");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) sx += sigma_n[k], sy += tau[k], sxx += sigma_n[k] * sigma_n[k], sxy += sigma_n[k] * tau[k];
  const double nn = static_cast<double>(n), det = nn * sxx - sx * sx;
  if (!(std::abs(det) > 0)) throw std::invalid_argument("a Mohr-Coulomb fit needs two or more different normal stresses");
  MohrCoulomb fit;
  fit.friction = (nn * sxy - sx * sy) / det;
  fit.cohesion = (sy - fit.friction * sx) / nn;
  const double mean = sy / nn;
  double total = 0, residual = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = tau[k] - (fit.cohesion + fit.friction * sigma_n[k]);
    residual += r * r, total += (tau[k] - mean) * (tau[k] - mean);
  }
  fit.r2 = total > 0 ? 1 - residual / total : 1.0;
  return fit;
}

}  // namespace quicksand::cli::study
