#pragma once
#include "quicksand/interfaces/contact_model.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::none {

/// No contact forces: particles pass through each other (an ideal gas of spheres).
class NoContact final : public ContactModel {
 public:
  explicit NoContact(Parameters&) {}
  std::size_t history_size() const override { return 0; }
  double interaction_range() const override { return 0.0; }
  void add_forces(SimulationState&) override {}
};

}  // namespace quicksand::none
