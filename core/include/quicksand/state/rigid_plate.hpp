#pragma once
#include <array>
#include <string>

namespace quicksand {

/// How a rigid plate moves along one axis.
enum class PlateAxis {
  free,        ///< integrated under its contact, external and (optionally) gravity forces
  prescribed,  ///< moves at the prescribed velocity (0: held fixed)
};

/// A rigid body of glued particles (a rough plate of a shear cell) that translates without
/// rotating. Its members are the particles whose `body` is its index; no contacts are computed
/// between members of one plate. SI units; forces act on the plate.
struct RigidPlate {
  std::string name;
  double mass = 0;                                  ///< kg (members' sum unless the case sets it)
  double area = 0;                                  ///< m^2, footprint for stresses (box x-y area by default)
  bool gravity = true;                              ///< whether gravity acts on the plate
  std::array<PlateAxis, 3> axis = {PlateAxis::prescribed, PlateAxis::prescribed, PlateAxis::prescribed};
  std::array<double, 3> velocity = {0, 0, 0};       ///< m/s (prescribed axes: the prescribed value)
  std::array<double, 3> displacement = {0, 0, 0};   ///< m, since the start
  std::array<double, 3> external_force = {0, 0, 0}; ///< N, set by the case or a controller
  std::array<double, 3> contact_force = {0, 0, 0};  ///< N, sum over the members of the last substep
  std::array<double, 3> fluid_force = {0, 0, 0};    ///< N, pore pressure on an undrained plate (set by the coupling)
};

}  // namespace quicksand
