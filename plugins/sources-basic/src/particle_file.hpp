#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quicksand/state/domain.hpp"

namespace quicksand::sources {

/// The largest particle file the file sources read, bytes: 1 GiB, about 10^7 spheres at ~100
/// bytes a line, whose state (~300 bytes a sphere with its contacts) already takes a few GB.
inline constexpr std::uintmax_t max_particle_file_bytes = std::uintmax_t{1} << 30;
/// Pairs overlapping by more than this fraction of the smaller diameter are counted in a warning.
inline constexpr double overlap_warning_fraction = 0.01;
/// A pair overlapping by more than this fraction of the smaller diameter refuses the file: Hertz
/// contact assumes overlaps much below the radius, and such a start is explosive; it is almost
/// always a file in other units or with radii in the diameter column.
inline constexpr double overlap_refusal_fraction = 0.2;
/// Centres closer than this fraction of the pair's summed radii are coincident.
inline constexpr double coincident_fraction = 1e-9;

/// Opens a particle file after checking that it exists, is a regular file (not a folder, a
/// device such as /dev/zero, or a FIFO) and holds at most max_particle_file_bytes. Throws
/// ParameterError at /file.
std::ifstream open_particle_file(const std::string& file);

/// The finite number that is the whole of `token` ("1.0e-3abc", "nan", "inf" and "" give none).
std::optional<double> strict_number(std::string_view token);
/// The integer that is the whole of `token`.
std::optional<long long> strict_integer(std::string_view token);

/// "file:line: what", for a refusal at /file.
[[noreturn]] void refuse_line(const std::string& file, std::size_t line, const std::string& what,
                              const std::string& expected);

/// A sphere of a particle file: centre (m), radius (m) and the file's line it came from.
struct FileSphere {
  std::array<double, 3> centre;
  double radius;
  std::size_t line;
};

/// Refuses a sphere whose centre lies outside the box along an axis that is not periodic (where
/// the box has an extent: /domain's default 0 to 0 bounds nothing) or behind a wall's plane, coincident centres and overlaps beyond overlap_refusal_fraction (by the
/// minimum image along periodic axes), naming file:line; warns with a count of the pairs
/// overlapping beyond overlap_warning_fraction.
void check_placement(const std::vector<FileSphere>& spheres, const Domain& domain, const std::string& file);

}  // namespace quicksand::sources
