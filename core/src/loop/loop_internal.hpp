#pragma once
// What the coupled loop's files share: the time tolerance and the plate records of a checkpoint.
#include <ostream>
#include <string>
#include <vector>

#include "quicksand/io/binary_stream.hpp"
#include "quicksand/state/rigid_plate.hpp"

namespace quicksand::loop_detail {

/// Tolerance on comparisons of simulated times that are sums of many steps, in DEM steps.
constexpr double time_epsilon = 1e-9;

/// Writes the plates (name, mass, area, axes, motion and forces) for a checkpoint.
void save_plates(io::BinaryWriter& out, const std::vector<RigidPlate>& plates);
/// Reads what save_plates() wrote, checking counts and values (io::CheckpointError).
void restore_plates(io::BinaryReader& in, std::vector<RigidPlate>& plates);

}  // namespace quicksand::loop_detail
