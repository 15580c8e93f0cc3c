#pragma once
#include <cmath>
#include <numbers>

// The physics of the example drag law as stateless functions, SI units: the tests call them
// directly, and nothing here keeps state between calls.
namespace example_drag {

/// Cunningham slip correction C_c >= 1 (dimensionless) of a sphere of diameter `d` [m] in a gas
/// of mean free path `lambda` [m]: C_c = 1 + Kn (A1 + A2 exp(-A3 / Kn)), Kn = 2 lambda / d, with
/// Davies' constants A1 = 1.257, A2 = 0.400, A3 = 1.10. C_c = 1 at lambda = 0 (no slip).
/// Cunningham (1910) Proc. R. Soc. A 83:357; Davies (1945) Proc. Phys. Soc. 57:259.
inline double cunningham_correction(double lambda, double d) {
  const double kn = 2.0 * lambda / d;
  if (!(kn > 0)) return 1.0;
  return 1.0 + kn * (1.257 + 0.400 * std::exp(-1.10 / kn));
}

/// Drag coefficient f [kg/s] of an isolated sphere in creeping flow, F = f (u_f - v_p):
/// f = 3 pi mu d / C_c with `mu` the viscosity [Pa s] and `d` the diameter [m].
/// Stokes (1851) Trans. Camb. Phil. Soc. 9:8.
inline double stokes_cunningham_coefficient(double mu, double d, double lambda) {
  return 3.0 * std::numbers::pi * mu * d / cunningham_correction(lambda, d);
}

}  // namespace example_drag
