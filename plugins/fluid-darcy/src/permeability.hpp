#pragma once

namespace quicksand::darcy {

/// Kozeny-Carman permeability k = d^2 n^3 / (C (1 - n)^2), m^2, of a packing of spheres of
/// diameter d (m) at porosity n (in (0, 1)); C = 180 is Carman's constant, 150 the one the
/// Ergun viscous term implies (docs/theory.md §5). Carman (1937), Trans. Inst. Chem. Eng. 15:150.
inline double kozeny_carman(double diameter, double porosity, double constant) {
  const double solid = 1.0 - porosity;
  return diameter * diameter * porosity * porosity * porosity / (constant * solid * solid);
}

}  // namespace quicksand::darcy
