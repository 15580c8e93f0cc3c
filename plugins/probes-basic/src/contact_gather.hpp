#pragma once
#include <vector>

#include "contact_sample.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand::probes {

/// The touching contacts between free particles, read from the neighbour list: the set of
/// dem::touching_contacts() (centre distance < r_i + r_j, each contact once, across a periodic
/// face with j's touching image), with the forces of the last force evaluation.
struct GatheredContacts {
  std::vector<ContactSample> contacts;
  std::vector<double>
      height;  ///< z of each contact point (on the line of centres, r_i - delta/2 from i), m
};

/// The free-free touching contacts whose contact point lies in z_min <= z <= z_max (m). Empty
/// under contact.none.
GatheredContacts free_contacts(const SimulationState& state, double z_min, double z_max);

}  // namespace quicksand::probes
