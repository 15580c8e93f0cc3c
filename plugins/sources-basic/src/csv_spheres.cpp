#include "csv_spheres.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "particle_file.hpp"
#include "quicksand/errors.hpp"

namespace quicksand::sources {

namespace {
const std::string csv_form = "expected a header row with x, y, z, diameter (and optionally vx, vy, vz), then one sphere per row";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) {
    cell.erase(0, cell.find_first_not_of(" \t"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    cells.push_back(cell);
  }
  return cells;
}

[[noreturn]] void refuse(const std::string& file, const std::string& what) {
  throw ParameterError({"/file", fmt::format("cannot read {}: {}", file, what), {csv_form}});
}
}  // namespace

CsvSpheres::CsvSpheres(Parameters& params) : material_(params.string("material")), file_(params.string("file")) {
  std::ifstream in = open_particle_file(file_);
  std::string line;
  if (!std::getline(in, line)) refuse(file_, "the file is empty");
  const auto header = split(line);
  auto column = [&](const std::string& name) -> int {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int x = column("x"), y = column("y"), z = column("z"), d = column("diameter"), id = column("id");
  if (x < 0 || y < 0 || z < 0 || d < 0) refuse(file_, "the header lacks one of x, y, z, diameter");
  const int v[3] = {column("vx"), column("vy"), column("vz")};
  std::map<std::string, std::size_t> ids;  // the optional id column: id -> row
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line);
    auto number = [&](int c) {
      const auto name = header[static_cast<std::size_t>(c)];
      if (static_cast<std::size_t>(c) >= cells.size()) refuse_line(file_, row, fmt::format("the row has no column {}", name), csv_form);
      const auto value = strict_number(cells[static_cast<std::size_t>(c)]);
      if (!value)
        refuse_line(file_, row, fmt::format("{} is \"{}\", not a finite number", name, cells[static_cast<std::size_t>(c)]), csv_form);
      return *value;
    };
    Row r;
    r.line = row;
    r.seed.position[0] = number(x), r.seed.position[1] = number(y), r.seed.position[2] = number(z);
    const double diameter = number(d);
    if (!(diameter > 0)) refuse_line(file_, row, fmt::format("the diameter is {} m, not positive", diameter), csv_form);
    r.seed.radius = 0.5 * diameter;
    for (int k = 0; k < 3; ++k) r.seed.velocity[k] = v[k] >= 0 ? number(v[k]) : 0.0;
    if (id >= 0 && static_cast<std::size_t>(id) < cells.size()) {
      const auto [it, fresh] = ids.emplace(cells[static_cast<std::size_t>(id)], row);
      if (!fresh)
        refuse_line(file_, row, fmt::format("id {} is also the id of line {}", it->first, it->second), "every sphere needs its own id");
    }
    rows_.push_back(r);
  }
  if (rows_.empty()) refuse(file_, "no sphere rows");
}

void CsvSpheres::insert(SimulationState& state) {
  std::vector<FileSphere> spheres;
  spheres.reserve(rows_.size());
  for (const auto& r : rows_)
    spheres.push_back({{r.seed.position[0], r.seed.position[1], r.seed.position[2]}, r.seed.radius, r.line});
  check_placement(spheres, state.domain, file_);
  const std::int32_t material = state.materials.index_of(material_).value();
  state.particles.reserve(state.particles.size() + rows_.size());
  for (auto r : rows_) {
    r.seed.material = material;
    state.particles.add(r.seed, state.materials[material].density);
  }
}

}  // namespace quicksand::sources
