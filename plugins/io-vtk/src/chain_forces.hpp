#pragma once
#include <cmath>
#include <limits>
#include <vector>

namespace quicksand::io {

/// The force-chain colours of the reference paper's Fig. 4 (after Radjai et al. 1998): each
/// contact's normal force over the mean normal force of the contacts that carry one.
struct ChainForces {
  std::vector<double> ratio;  ///< F_n / <F_n> (1); 0 where F_n = 0
  std::vector<double> log10;  ///< log10(F_n / <F_n>); NaN where F_n = 0 (ParaView's NaN colour)
};

/// `normal` holds the contacts' F_n (N, >= 0); the mean <F_n> is over those with F_n > 0.
inline ChainForces chain_forces(const std::vector<double>& normal) {
  double sum = 0;
  std::size_t carrying = 0;
  for (const double f : normal)
    if (f > 0) sum += f, ++carrying;
  const double mean = carrying ? sum / static_cast<double>(carrying) : 0.0;
  ChainForces c{std::vector<double>(normal.size(), 0.0),
                std::vector<double>(normal.size(), std::numeric_limits<double>::quiet_NaN())};
  for (std::size_t k = 0; k < normal.size(); ++k)
    if (normal[k] > 0) c.ratio[k] = normal[k] / mean, c.log10[k] = std::log10(c.ratio[k]);
  return c;
}

}  // namespace quicksand::io
