// Plugin "sources_basic": particle sources that need no input files.
#include "csv_spheres.hpp"
#include "lammps_data.hpp"
#include "lattice.hpp"
#include "particle_list.hpp"
#include "random_spheres.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace quicksand::sources {
namespace {

void register_into(Registrar& r) {
  r.add<ParticleSource, Lattice>(
      {"lattice", "equal spheres on a simple cubic lattice", plugin_schemas::schema("source/lattice"), {}});
  r.add<ParticleSource, CsvSpheres>(
      {"csv", "spheres read from a CSV file with x, y, z, diameter columns", plugin_schemas::schema("source/csv"), {}});
  r.add<ParticleSource, LammpsData>(
      {"lammps_data", "spheres read from a LAMMPS data file (id type diameter density x y z)",
       plugin_schemas::schema("source/lammps_data"), {}});
  r.add<ParticleSource, RandomSpheres>(
      {"random_spheres", "random non-overlapping spheres, truncated Gaussian diameters (seeded)",
       plugin_schemas::schema("source/random_spheres"), {}});
  r.add<ParticleSource, ParticleList>(
      {"list", "spheres given one by one with their velocities", plugin_schemas::schema("source/list"), {}});
}

const PluginDescriptor descriptor =
    make_plugin_descriptor("sources_basic", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::sources

QUICKSAND_EXPORT_PLUGIN(quicksand::sources::descriptor)
