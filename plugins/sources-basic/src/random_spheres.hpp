#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::sources {

/// Diameters from a Gaussian (mean, sd) truncated at +-truncation sd, redrawn outside; seeded.
std::vector<double> truncated_gaussian_diameters(std::size_t count, double mean, double sd, double truncation,
                                                 std::uint64_t seed);

/// Random non-overlapping spheres in a box (schemas/source/random_spheres.schema.json).
class RandomSpheres final : public ParticleSource {
 public:
  /// No packing of spheres at random reaches past this solid fraction.
  static constexpr double random_close_packing = 0.64;
  explicit RandomSpheres(Parameters& params);
  /// Throws ParameterError when the box is too full to place every sphere.
  void insert(SimulationState& state) override;
  double count() const override { return static_cast<double>(count_); }

 private:
  std::string material_;
  std::size_t count_;
  double mean_, sd_, truncation_, spread_;
  std::array<double, 3> lower_{}, upper_{};
  std::uint64_t seed_;
  std::size_t attempts_;
};

}  // namespace quicksand::sources
