#pragma once
#include <filesystem>
#include <vector>

namespace quicksand::cli::study {

/// Steady shear stress of a strain-controlled run: mean and standard deviation of tau over the
/// second half of the samples of its shear.csv that have a positive shear strain, Pa; with
/// the mean sigma_n over them.
struct SteadyState {
  double tau = 0, tau_sd = 0, sigma_n = 0;
  std::size_t samples = 0;
};
SteadyState steady_state(const std::filesystem::path& shear_csv);

/// Least-squares Mohr-Coulomb line tau = c + mu sigma_n through (sigma_n, tau) points, with R^2.
struct MohrCoulomb {
  double cohesion = 0;  ///< c, Pa
  double friction = 0;  ///< mu_MC
  double r2 = 0;
};
MohrCoulomb fit_mohr_coulomb(const std::vector<double>& sigma_n, const std::vector<double>& tau);

}  // namespace quicksand::cli::study
