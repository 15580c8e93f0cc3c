#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "quicksand/interfaces/boundary_controller.hpp"
#include "quicksand/parameters.hpp"
#include "quicksand/time_function.hpp"

namespace quicksand::shear {

/// Holds the total normal stress on a plate at a target sigma_n(t) (Pa, compression positive):
/// the force its contacts carry plus the fluid's on it (an undrained top), over its area.
/// "velocity": a velocity servo along z with a gain from the contacts' Hertz stiffness and a
/// speed cap; "force": the plate free along z under the dead load sigma_n A
/// (schemas/controller/servo_normal_stress.schema.json).
class ServoNormalStress final : public BoundaryController {
 public:
  explicit ServoNormalStress(Parameters& params);
  void check(const SimulationState& state) const override;
  void initialize(SimulationState& state, const RunContext& run) override;
  void apply(SimulationState& state) override;

 private:
  double contact_stiffness(const SimulationState& state);

  std::string plate_name_;
  TimeFunction stress_;
  bool force_mode_;
  double gain_, max_speed_;
  double direction_ = -1;  // +1 when the layer lies above the plate (a bottom plate)
  std::size_t plate_ = 0;
  std::vector<std::size_t> plate_pairs_;  // the pairs with exactly one member of the plate
  std::uint64_t pairs_generation_ = ~std::uint64_t{0};
};

}  // namespace quicksand::shear
