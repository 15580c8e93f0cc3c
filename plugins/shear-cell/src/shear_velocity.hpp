#pragma once
#include <string>

#include "quicksand/interfaces/boundary_controller.hpp"
#include "quicksand/parameters.hpp"
#include "quicksand/time_function.hpp"

namespace quicksand::shear {

/// Strain control: the plate moves along x at the prescribed velocity v(t), m/s
/// (schemas/controller/shear_velocity.schema.json).
class ShearVelocity final : public BoundaryController {
 public:
  explicit ShearVelocity(Parameters& params);
  void check(const SimulationState& state) const override;
  void initialize(SimulationState& state, const RunContext& run) override;
  void apply(SimulationState& state) override;

 private:
  std::string plate_name_;
  TimeFunction velocity_;
  std::size_t plate_ = 0;
};

/// Stress control: the plate is free along x under the horizontal load tau(t) A (Pa, along +x)
/// and its contact forces, so it creeps while the layer carries tau and slips when it cannot
/// (schemas/controller/shear_stress.schema.json).
class ShearStress final : public BoundaryController {
 public:
  explicit ShearStress(Parameters& params);
  void check(const SimulationState& state) const override;
  void initialize(SimulationState& state, const RunContext& run) override;
  void apply(SimulationState& state) override;

 private:
  std::string plate_name_;
  TimeFunction stress_;
  std::size_t plate_ = 0;
};

/// Drives the fluid's base pressure p_base(t), Pa, instead of the solver's own base_pressure
/// (schemas/controller/pore_pressure.schema.json). Set each substep to the value at the end of
/// the fluid step it belongs to.
class PorePressure final : public BoundaryController {
 public:
  explicit PorePressure(Parameters& params);
  void check(const SimulationState& state) const override;
  bool drives_base_pressure() const override { return true; }
  void initialize(SimulationState& state, const RunContext& run) override;
  void apply(SimulationState& state) override;

 private:
  TimeFunction pressure_;
};

}  // namespace quicksand::shear
