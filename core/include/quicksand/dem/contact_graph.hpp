#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "quicksand/state/simulation_state.hpp"

namespace quicksand::dem {

/// The touching particle-particle contacts (centre distance < r_i + r_j) between free local
/// particles, as pairs of local indices (a ghost is replaced by its owner).
std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_contacts(const SimulationState& state);

}  // namespace quicksand::dem
