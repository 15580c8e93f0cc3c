#include "particle_file.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "quicksand/errors.hpp"

namespace quicksand::sources {

namespace fs = std::filesystem;

std::ifstream open_particle_file(const std::string& file) {
  auto refuse = [&](const std::string& what, const std::string& hint) {
    throw ParameterError({"/file", fmt::format("cannot read {}: {}", file, what), {hint}});
  };
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (!fs::exists(status)) refuse("the file does not exist", "paths are relative to the case file");
  if (!fs::is_regular_file(status)) refuse("it is not a regular file", "give a text file of spheres (not a folder, a device or a pipe)");
  const auto bytes = fs::file_size(file, ec);
  if (ec || bytes > max_particle_file_bytes)
    refuse(fmt::format("it is {} bytes, more than the {} a particle file may hold", bytes, max_particle_file_bytes),
           "split the spheres over several sources");
  std::ifstream in(file);
  if (!in) refuse("the file cannot be opened", "check its permissions");
  return in;
}

std::optional<double> strict_number(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> strict_integer(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  long long v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return v;
}

void refuse_line(const std::string& file, std::size_t line, const std::string& what, const std::string& expected) {
  throw ParameterError({"/file", fmt::format("{}:{}: {}", file, line, what), {expected}});
}

namespace {
using Cell = std::array<std::int64_t, 3>;

// Linked cells of edge >= the largest diameter over the spheres (wrapped along periodic axes),
// so that every overlapping pair lies in neighbouring cells.
struct CellGrid {
  std::array<double, 3> lower{}, edge{};
  std::array<std::int64_t, 3> count{};
  std::array<bool, 3> periodic{};
  std::vector<std::pair<Cell, std::size_t>> sorted;  // (cell, sphere), by cell

  Cell cell_of(const std::array<double, 3>& c) const {
    Cell k{};
    for (int a = 0; a < 3; ++a) {
      auto i = static_cast<std::int64_t>(std::floor((c[a] - lower[a]) / edge[a]));
      k[a] = periodic[a] ? ((i % count[a]) + count[a]) % count[a] : std::clamp<std::int64_t>(i, 0, count[a] - 1);
    }
    return k;
  }
};

CellGrid make_grid(const std::vector<FileSphere>& spheres, const Box& box) {
  CellGrid g;
  double reach = 0;
  for (const auto& s : spheres) reach = std::max(reach, 2 * s.radius);
  for (int a = 0; a < 3; ++a) {
    g.periodic[a] = box.periodic[a];
    double lo = box.lower[a], hi = box.upper[a];
    if (!g.periodic[a]) {
      lo = hi = spheres.front().centre[a];
      for (const auto& s : spheres) lo = std::min(lo, s.centre[a]), hi = std::max(hi, s.centre[a]);
    }
    const double length = std::max(hi - lo, reach);
    g.count[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::min(length / reach, 1e6)));
    g.lower[a] = lo;
    g.edge[a] = length / static_cast<double>(g.count[a]);
  }
  for (std::size_t i = 0; i < spheres.size(); ++i) g.sorted.emplace_back(g.cell_of(spheres[i].centre), i);
  std::sort(g.sorted.begin(), g.sorted.end());
  return g;
}

// The distinct cells next to `i` along axis a (wrapped where periodic).
std::vector<std::int64_t> neighbours_along(const CellGrid& g, int a, std::int64_t i) {
  std::vector<std::int64_t> out;
  for (std::int64_t d = -1; d <= 1; ++d) {
    std::int64_t j = i + d;
    if (g.periodic[a]) j = ((j % g.count[a]) + g.count[a]) % g.count[a];
    if (j < 0 || j >= g.count[a] || std::find(out.begin(), out.end(), j) != out.end()) continue;
    out.push_back(j);
  }
  return out;
}

struct Overlaps {
  std::size_t warned = 0;
  double largest = 0;
  std::size_t line_a = 0, line_b = 0;
};

void check_pair(const FileSphere& s, const FileSphere& t, const Box& box, const std::string& file, Overlaps& o) {
  std::array<double, 3> d{};
  for (int a = 0; a < 3; ++a) {
    d[a] = t.centre[a] - s.centre[a];
    if (box.periodic[a]) d[a] -= box.length(a) * std::round(d[a] / box.length(a));
  }
  const double distance = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double sum = s.radius + t.radius;
  if (distance <= coincident_fraction * sum)
    refuse_line(file, t.line, fmt::format("the sphere has the same centre as the one of line {} ({}, {}, {})", s.line,
                                          s.centre[0], s.centre[1], s.centre[2]),
                "two spheres cannot share a centre: remove one");
  const double overlap = (sum - distance) / (2 * std::min(s.radius, t.radius));
  if (overlap > overlap_refusal_fraction)
    refuse_line(file, t.line, fmt::format("the sphere overlaps the one of line {} by {:.3g} of the smaller diameter", s.line, overlap),
                fmt::format("at most {} is allowed (Hertz contact needs small overlaps): are the units metres, and the "
                            "diameter column diameters?", overlap_refusal_fraction));
  if (overlap > overlap_warning_fraction) {
    ++o.warned;
    if (overlap > o.largest) o.largest = overlap, o.line_a = s.line, o.line_b = t.line;
  }
}
}  // namespace

void check_placement(const std::vector<FileSphere>& spheres, const Domain& domain, const std::string& file) {
  const Box& box = domain.box;
  for (const auto& s : spheres) {
    for (int a = 0; a < 3; ++a)
      if (!box.periodic[a] && box.upper[a] > box.lower[a] && (s.centre[a] < box.lower[a] || s.centre[a] > box.upper[a]))
        refuse_line(file, s.line, fmt::format("the sphere's centre {} = {} m lies outside the domain, {} to {} m", "xyz"[a],
                                              s.centre[a], box.lower[a], box.upper[a]),
                    "move the sphere inside /domain, or widen /domain");
    for (std::size_t w = 0; w < domain.walls.size(); ++w) {
      const Wall& wall = domain.walls[w];
      double side = 0;
      for (int a = 0; a < 3; ++a) side += (s.centre[a] - wall.point[a]) * wall.normal[a];
      if (side < 0)
        refuse_line(file, s.line, fmt::format("the sphere's centre ({}, {}, {}) lies {:.3g} m behind wall {}", s.centre[0],
                                              s.centre[1], s.centre[2], -side, w),
                    "a sphere must start on the side of a wall that its normal points to");
    }
  }
  if (spheres.size() < 2) return;
  const CellGrid g = make_grid(spheres, box);
  Overlaps o;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Cell c = g.cell_of(spheres[i].centre);
    for (const auto x : neighbours_along(g, 0, c[0]))
      for (const auto y : neighbours_along(g, 1, c[1]))
        for (const auto z : neighbours_along(g, 2, c[2])) {
          const Cell n{x, y, z};
          auto it = std::lower_bound(g.sorted.begin(), g.sorted.end(), std::pair{n, std::size_t{0}});
          for (; it != g.sorted.end() && it->first == n; ++it)
            if (it->second > i) check_pair(spheres[i], spheres[it->second], box, file, o);
        }
  }
  if (o.warned > 0)
    spdlog::warn("{}: {} of spheres {} by more than {} of the smaller diameter (the largest {:.3g}, lines {} and {})", file,
                 o.warned == 1 ? "1 pair" : fmt::format("{} pairs", o.warned), o.warned == 1 ? "overlaps" : "overlap",
                 overlap_warning_fraction, o.largest, o.line_a, o.line_b);
}

}  // namespace quicksand::sources
