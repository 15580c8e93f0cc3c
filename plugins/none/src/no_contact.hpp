#pragma once
#include <limits>

#include "quicksand/interfaces/contact_model.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::none {

/// No contact forces: particles pass through each other (an ideal gas of spheres).
class NoContact final : public ContactModel {
 public:
  explicit NoContact(Parameters&) {}
  std::size_t history_size() const override { return 0; }
  bool needs_pairs() const override { return false; }
  void initialize(const SimulationState&) override {}
  void add_forces(ContactView&) override {}
  /// No stiffness, no stability bound.
  double max_stable_time_step(const SimulationState&) const override { return std::numeric_limits<double>::infinity(); }
};

}  // namespace quicksand::none
