#include "lammps_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "quicksand/errors.hpp"

namespace quicksand::sources {

namespace {
[[noreturn]] void refuse(const std::string& file, const std::string& what) {
  throw ParameterError({"/file", fmt::format("cannot read {}: {}", file, what),
                        {"expected a LAMMPS data file with an Atoms section of lines: id type diameter density x y z"}});
}

// The header count "N atoms", then the lines of the Atoms section.
std::vector<std::string> atom_lines(std::istream& in, const std::string& file, std::size_t& declared) {
  std::string line;
  declared = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::size_t n;
    std::string word;
    if (s >> n >> word && word == "atoms") declared = n;
    if (line.rfind("Atoms", 0) == 0) break;
  }
  if (in.eof()) refuse(file, "no Atoms section");
  std::vector<std::string> lines;
  while (lines.size() < declared && std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  return lines;
}
}  // namespace

LammpsData::LammpsData(Parameters& params) : material_(params.string("material")) {
  const std::string file = params.string("file");
  std::ifstream in(file);
  if (!in) refuse(file, "the file does not exist or cannot be opened");
  std::size_t declared = 0;
  const auto lines = atom_lines(in, file, declared);
  if (declared == 0 || lines.size() != declared)
    refuse(file, fmt::format("the header declares {} atoms, the Atoms section has {}", declared, lines.size()));
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::istringstream s(lines[k]);
    Atom a{};
    int type;
    if (!(s >> a.id >> type >> a.diameter >> a.density >> a.x >> a.y >> a.z) || !(a.diameter > 0))
      refuse(file, fmt::format("Atoms line {} is not \"id type diameter density x y z\": {}", k + 1, lines[k]));
    atoms_.push_back(a);
  }
  std::sort(atoms_.begin(), atoms_.end(), [](const Atom& l, const Atom& r) { return l.id < r.id; });
  read_velocities(in, file);
}

void LammpsData::read_velocities(std::istream& in, const std::string& file) {
  std::string line;
  while (std::getline(in, line) && line.rfind("Velocities", 0) != 0) {
  }
  if (!in) return;  // no Velocities section: the spheres start at rest
  std::size_t read = 0;
  while (read < atoms_.size() && std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream s(line);
    long long id;
    double v[6];
    if (!(s >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5]))
      refuse(file, "a Velocities line is not \"id vx vy vz wx wy wz\": " + line);
    auto it = std::lower_bound(atoms_.begin(), atoms_.end(), id, [](const Atom& a, long long k) { return a.id < k; });
    if (it == atoms_.end() || it->id != id) refuse(file, fmt::format("Velocities name atom {}, which is not in Atoms", id));
    for (int k = 0; k < 3; ++k) it->v[k] = v[k], it->w[k] = v[3 + k];
    ++read;
  }
}

void LammpsData::insert(SimulationState& state) {
  const std::int32_t material = state.materials.index_of(material_).value();
  const double density = state.materials[material].density;
  auto& p = state.particles;
  p.reserve(p.size() + atoms_.size());
  for (const auto& a : atoms_) {
    if (std::abs(a.density - density) > 1e-9 * density)
      throw ParameterError({"/material", fmt::format("atom {} has density {} kg/m^3 in the file, the material {}", a.id,
                                                     a.density, density),
                            {"give the material the file's density"}});
    ParticleSeed seed;
    seed.position[0] = a.x, seed.position[1] = a.y, seed.position[2] = a.z;
    seed.radius = 0.5 * a.diameter;
    seed.material = material;
    for (int k = 0; k < 3; ++k) seed.velocity[k] = a.v[k], seed.angular_velocity[k] = a.w[k];
    p.add(seed, density);
  }
}

}  // namespace quicksand::sources
