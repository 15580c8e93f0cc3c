#include "lammps_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "particle_file.hpp"
#include "quicksand/errors.hpp"

namespace quicksand::sources {

namespace {
const std::string atoms_form = "expected a LAMMPS data file with an Atoms section of lines: id type diameter density x y z";
const std::string velocities_form = "a Velocities line is \"id vx vy vz wx wy wz\"";

[[noreturn]] void refuse(const std::string& file, const std::string& what) {
  throw ParameterError({"/file", fmt::format("cannot read {}: {}", file, what), {atoms_form}});
}

// The whitespace-separated words of a line before any '#' comment.
std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

// Reads the line's words from `first` on as numbers, refusing one that is not wholly a finite number.
void numbers(const std::vector<std::string>& w, std::size_t first, double* to, std::size_t n, const std::string& file,
             std::size_t line, const char* const* names, const std::string& form) {
  for (std::size_t k = 0; k < n; ++k) {
    const auto v = strict_number(w[first + k]);
    if (!v) refuse_line(file, line, fmt::format("{} is \"{}\", not a finite number", names[k], w[first + k]), form);
    to[k] = *v;
  }
}

// The header count "N atoms", then the lines of the Atoms section with their line numbers.
std::vector<std::pair<std::size_t, std::string>> atom_lines(std::istream& in, const std::string& file,
                                                            std::size_t& declared, std::size_t& line_no) {
  std::string line;
  declared = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto w = words(line);
    if (w.size() >= 2 && w[1] == "atoms")
      if (const auto n = strict_integer(w[0]); n && *n > 0) declared = static_cast<std::size_t>(*n);
    if (line.rfind("Atoms", 0) == 0) break;
  }
  if (in.eof()) refuse(file, "no Atoms section");
  std::vector<std::pair<std::size_t, std::string>> lines;
  while (lines.size() < declared && std::getline(in, line)) {
    ++line_no;
    if (!blank(line)) lines.emplace_back(line_no, line);
  }
  return lines;
}
}  // namespace

LammpsData::LammpsData(Parameters& params) : material_(params.string("material")), file_(params.string("file")) {
  std::ifstream in = open_particle_file(file_);
  std::size_t declared = 0, line_no = 0;
  const auto lines = atom_lines(in, file_, declared, line_no);
  if (declared == 0 || lines.size() != declared)
    refuse(file_, fmt::format("the header declares {} atoms, the Atoms section has {}", declared, lines.size()));
  static const char* const names[] = {"the diameter", "the density", "x", "y", "z"};
  for (const auto& [number, text] : lines) {
    const auto w = words(text);
    Atom a{};
    a.line = number;
    const auto id = w.size() >= 7 ? strict_integer(w[0]) : std::nullopt;
    if (!id || !strict_integer(w[1]))
      refuse_line(file_, number, fmt::format("the Atoms line is not \"id type diameter density x y z\": {}", text), atoms_form);
    a.id = *id;
    double v[5];
    numbers(w, 2, v, 5, file_, number, names, atoms_form);
    a.diameter = v[0], a.density = v[1], a.x = v[2], a.y = v[3], a.z = v[4];
    if (!(a.diameter > 0)) refuse_line(file_, number, fmt::format("the diameter is {} m, not positive", a.diameter), atoms_form);
    if (!(a.density > 0)) refuse_line(file_, number, fmt::format("the density is {} kg/m^3, not positive", a.density), atoms_form);
    atoms_.push_back(a);
  }
  std::stable_sort(atoms_.begin(), atoms_.end(), [](const Atom& l, const Atom& r) { return l.id < r.id; });
  for (std::size_t k = 1; k < atoms_.size(); ++k)
    if (atoms_[k].id == atoms_[k - 1].id)
      refuse_line(file_, atoms_[k].line, fmt::format("atom id {} is also the id of line {}", atoms_[k].id, atoms_[k - 1].line),
                  "every atom needs its own id");
  read_velocities(in, line_no);
}

void LammpsData::read_velocities(std::istream& in, std::size_t line_no) {
  std::string line;
  while (std::getline(in, line) && line.rfind("Velocities", 0) != 0) ++line_no;
  if (!in) return;  // no Velocities section: the spheres start at rest
  ++line_no;
  static const char* const names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  std::size_t read = 0;
  while (read < atoms_.size() && std::getline(in, line)) {
    ++line_no;
    if (blank(line)) continue;
    const auto w = words(line);
    const auto id = w.size() >= 7 ? strict_integer(w[0]) : std::nullopt;
    if (!id) refuse_line(file_, line_no, "the Velocities line is not \"id vx vy vz wx wy wz\": " + line, velocities_form);
    double v[6];
    numbers(w, 1, v, 6, file_, line_no, names, velocities_form);
    auto it = std::lower_bound(atoms_.begin(), atoms_.end(), *id, [](const Atom& a, long long k) { return a.id < k; });
    if (it == atoms_.end() || it->id != *id)
      refuse_line(file_, line_no, fmt::format("the Velocities name atom {}, which is not in Atoms", *id), velocities_form);
    for (int k = 0; k < 3; ++k) it->v[k] = v[k], it->w[k] = v[3 + k];
    ++read;
  }
}

void LammpsData::insert(SimulationState& state) {
  const std::int32_t material = state.materials.index_of(material_).value();
  const double density = state.materials[material].density;
  std::vector<FileSphere> spheres;
  spheres.reserve(atoms_.size());
  for (const auto& a : atoms_) spheres.push_back({{a.x, a.y, a.z}, 0.5 * a.diameter, a.line});
  check_placement(spheres, state.domain, file_);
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
