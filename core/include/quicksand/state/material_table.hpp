#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace quicksand {

/// Bulk properties of one material of the case's `materials` table (SI units).
struct Material {
  std::string name;
  double density = 0;          ///< kg/m^3
  double youngs_modulus = 0;   ///< Pa; 0 when the case gives none (a law with its own stiffness)
  double poisson_ratio = 0;    ///< dimensionless, in (-1, 0.5); 0 when not given
  double friction = 0;         ///< Coulomb sliding friction coefficient, dimensionless
  double restitution = 1;      ///< normal coefficient of restitution of a binary impact
  double rolling_friction = 0; ///< rolling-resistance coefficient mu_r, dimensionless
  /// Whether the case gave the elastic constants (youngs_modulus, with poisson_ratio).
  bool has_elasticity() const { return youngs_modulus > 0; }
  /// Shear modulus G = E / (2 (1 + nu)), Pa.
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// The case's materials, addressed by index (particles store the index) or by name.
class MaterialTable {
 public:
  /// Reads the validated `materials` object of a case; names keep their JSON order (sorted).
  static MaterialTable from_json(const nlohmann::json& materials);
  /// Index of the material called `name`, if present.
  std::optional<std::int32_t> index_of(std::string_view name) const;
  /// The material at `index`.
  const Material& operator[](std::int32_t index) const { return materials_[index]; }
  /// Number of materials.
  std::size_t size() const { return materials_.size(); }
  /// Sets the friction coefficient of material `index` (a schedule); bumps version().
  void set_friction(std::int32_t index, double friction) {
    materials_[index].friction = friction;
    ++version_;
  }
  /// Counts changes since the start, so that models caching pair coefficients can refresh them.
  std::uint64_t version() const { return version_; }

 private:
  std::vector<Material> materials_;
  std::uint64_t version_ = 0;
};

}  // namespace quicksand
