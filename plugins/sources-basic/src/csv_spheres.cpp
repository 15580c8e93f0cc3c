#include "csv_spheres.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "quicksand/errors.hpp"

namespace quicksand::sources {

namespace {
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
  throw ParameterError({"/file", fmt::format("cannot read {}: {}", file, what),
                        {"expected a header row with x, y, z, diameter (and optionally vx, vy, vz), then one sphere per row"}});
}
}  // namespace

CsvSpheres::CsvSpheres(Parameters& params) : material_(params.string("material")) {
  const std::string file = params.string("file");
  std::ifstream in(file);
  if (!in) refuse(file, "the file does not exist or cannot be opened");
  std::string line;
  if (!std::getline(in, line)) refuse(file, "the file is empty");
  const auto header = split(line);
  auto column = [&](const std::string& name) -> int {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int x = column("x"), y = column("y"), z = column("z"), d = column("diameter");
  if (x < 0 || y < 0 || z < 0 || d < 0) refuse(file, "the header lacks one of x, y, z, diameter");
  const int v[3] = {column("vx"), column("vy"), column("vz")};
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line);
    auto number = [&](int c) {
      try {
        return std::stod(cells.at(static_cast<std::size_t>(c)));
      } catch (const std::exception&) {
        refuse(file, fmt::format("row {} has no number in column {}", row, header[static_cast<std::size_t>(c)]));
      }
    };
    ParticleSeed seed;
    seed.position[0] = number(x), seed.position[1] = number(y), seed.position[2] = number(z);
    seed.radius = 0.5 * number(d);
    if (!(seed.radius > 0)) refuse(file, fmt::format("row {} has a diameter that is not positive", row));
    for (int k = 0; k < 3; ++k) seed.velocity[k] = v[k] >= 0 ? number(v[k]) : 0.0;
    seeds_.push_back(seed);
  }
  if (seeds_.empty()) refuse(file, "no sphere rows");
}

void CsvSpheres::insert(SimulationState& state) {
  const std::int32_t material = state.materials.index_of(material_).value();
  state.particles.reserve(state.particles.size() + seeds_.size());
  for (auto seed : seeds_) {
    seed.material = material;
    state.particles.add(seed, state.materials[material].density);
  }
}

}  // namespace quicksand::sources
