#include "vtk_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "quicksand/dem/contact_graph.hpp"
#include "chain_forces.hpp"
#include "vtp_format.hpp"

namespace quicksand::io {

namespace fs = std::filesystem;

VtkWriter::VtkWriter(Parameters& params)
    : contacts_(params.boolean("contacts")), fluid_(params.boolean("fluid")), folder_(params.string("folder")) {}

void VtkWriter::initialize(const SimulationState&, const RunContext& run) {
  files_ = run.files;
  fs::create_directories(run.output_dir / folder_);
  if (files_->resumes_in_place()) {  // the snapshots written before the checkpoint stay in the collections
    const double last = files_->resuming()->time + files_->resuming()->half_step;
    const auto particles = read_collection(run.output_dir / "particles.pvd", last);
    times_ = particles.times, particle_files_ = particles.files;
    if (contacts_) contact_files_ = read_collection(run.output_dir / "contacts.pvd", last).files;
    if (fluid_) fluid_files_ = read_collection(run.output_dir / "fluid.pvd", last).files;
  }
}

void VtkWriter::write(const SimulationState& state) {
  // The next number not yet in the collection (after a restart the collection may hold a
  // pre-failure snapshot numbered after snapshots it no longer lists).
  std::size_t k = times_.size();
  while (std::find(particle_files_.begin(), particle_files_.end(), fmt::format("{}/particles_{:06d}.vtp", folder_, k)) !=
         particle_files_.end())
    ++k;
  const std::string particles = fmt::format("{}/particles_{:06d}.vtp", folder_, k);
  write_particles(state, particles);
  times_.push_back(state.step.time);
  particle_files_.push_back(particles);
  if (contacts_) {
    const std::string contacts = fmt::format("{}/contacts_{:06d}.vtp", folder_, k);
    write_contacts(state, contacts);
    contact_files_.push_back(contacts);
  }
  if (fluid_ && state.fluid.active) {
    const std::string fluid = fmt::format("{}/fluid_{:06d}.vts", folder_, k);
    write_fluid(state, fluid);
    fluid_files_.push_back(fluid);
  }
  // Rewritten every time, so that the collections are complete even after a failed run.
  write_collections();
}

void VtkWriter::write_particles(const SimulationState& state, const std::string& file) const {
  const auto& p = state.particles;
  const std::size_t n = p.size();
  std::vector<double> points(3 * n), radius(n), v(3 * n), w(3 * n), f(3 * n), turned(n), angle(n);
  std::vector<std::int64_t> tag(n), motion(n), coordination(n, 0), connectivity(n), offsets(n);
  for (const auto& [a, b] : dem::touching_contacts(state)) ++coordination[a], ++coordination[b];
  for (std::size_t i = 0; i < n; ++i) {
    const double pos[3] = {p.x[i], p.y[i], p.z[i]}, vel[3] = {p.vx[i], p.vy[i], p.vz[i]},
                 spin[3] = {p.wx[i], p.wy[i], p.wz[i]}, force[3] = {p.fx[i], p.fy[i], p.fz[i]};
    for (int c = 0; c < 3; ++c) {
      points[3 * i + c] = pos[c];
      v[3 * i + c] = vel[c];
      w[3 * i + c] = spin[c];
      f[3 * i + c] = force[c];
    }
    radius[i] = p.radius[i];
    turned[i] = p.turned[i];
    angle[i] = std::sqrt(p.rx[i] * p.rx[i] + p.ry[i] * p.ry[i] + p.rz[i] * p.rz[i]);
    tag[i] = static_cast<std::int64_t>(p.tag[i]);
    motion[i] = static_cast<std::int64_t>(p.motion[i]);
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  std::ostringstream out;
  write_polydata(out, points, {Cells::verts, connectivity, offsets},
                 {float64_array("radius", radius), float64_array("velocity", v, 3), float64_array("angular_velocity", w, 3),
                  float64_array("rotation", turned), float64_array("rotation_angle", angle),
                  int64_array("coordination", coordination),
                  float64_array("force", f, 3), int64_array("motion", motion), int64_array("tag", tag)},
                 {});
  files_->write_file(file, out.str());
}

void VtkWriter::write_contacts(const SimulationState& state, const std::string& file) const {
  const auto& p = state.particles;
  std::vector<double> points, normal, tangential;
  std::vector<std::int64_t> connectivity, offsets;
  if (state.pairs) {
    const auto& pairs = *state.pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if (pairs.normal_force[k] <= 0 && pairs.tangential_force[k] <= 0) continue;  // not touching
      for (std::size_t q : {std::size_t{pairs.i[k]}, std::size_t{pairs.j[k]}}) {
        points.insert(points.end(), {p.x[q], p.y[q], p.z[q]});  // a ghost end sits at its image
        connectivity.push_back(static_cast<std::int64_t>(connectivity.size()));
      }
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
      normal.push_back(pairs.normal_force[k]);
      tangential.push_back(pairs.tangential_force[k]);
    }
  }
  const ChainForces chains = chain_forces(normal);
  std::ostringstream out;
  write_polydata(out, points, {Cells::lines, connectivity, offsets}, {},
                 {float64_array("normal_force", normal), float64_array("tangential_force", tangential),
                  float64_array("normal_force_ratio", chains.ratio), float64_array("log10_normal_force_ratio", chains.log10)});
  files_->write_file(file, out.str());
}

void VtkWriter::write_fluid(const SimulationState& state, const std::string& file) const {
  const FluidGrid& g = state.fluid;
  const auto [nx, ny, nz] = g.cells;
  std::vector<double> points;
  points.reserve(3 * (nx + 1) * (ny + 1) * (nz + 1));
  for (std::size_t iz = 0; iz <= nz; ++iz)
    for (std::size_t iy = 0; iy <= ny; ++iy)
      for (std::size_t ix = 0; ix <= nx; ++ix) {
        points.push_back(g.x0 + static_cast<double>(ix) * g.dx());
        points.push_back(g.y0 + static_cast<double>(iy) * g.dy());
        points.push_back(g.z_bottom + static_cast<double>(iz) * g.dz());
      }
  const std::size_t n = g.count();
  std::vector<double> porosity(n), solid(3 * n), fluid(3 * n);
  for (std::size_t c = 0; c < n; ++c) {
    porosity[c] = g.porosity(c);
    solid[3 * c] = g.solid_vx[c], solid[3 * c + 1] = g.solid_vy[c], solid[3 * c + 2] = g.solid_vz[c];
    fluid[3 * c] = g.fluid_vx[c], fluid[3 * c + 1] = g.fluid_vy[c], fluid[3 * c + 2] = g.fluid_vz[c];
  }
  std::ostringstream out;
  const std::size_t cells[3] = {nx, ny, nz};
  write_structured_grid(out, cells, points,
                        {float64_array("pressure", g.pressure), float64_array("porosity", porosity),
                         float64_array("permeability", g.permeability), float64_array("diameter", g.diameter),
                         float64_array("solid_velocity", solid, 3), float64_array("fluid_velocity", fluid, 3)});
  files_->write_file(file, out.str());
}

void VtkWriter::write_collections() const {
  const auto write = [&](const char* name, const std::vector<std::string>& files) {
    std::ostringstream out;
    write_collection(out, times_, files);
    files_->write_file(name, out.str());
  };
  write("particles.pvd", particle_files_);
  if (contacts_) write("contacts.pvd", contact_files_);
  if (!fluid_files_.empty()) write("fluid.pvd", fluid_files_);
}

}  // namespace quicksand::io
