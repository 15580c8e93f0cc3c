// Plugin "io_text": text outputs (LAMMPS data files, CSV time series, fluid profiles and monitors,
// contacts, pressure slices).
#include "contacts_writer.hpp"
#include "fluid_monitor_writer.hpp"
#include "fluid_profiles_writer.hpp"
#include "lammps_data_writer.hpp"
#include "pressure_slice_writer.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "time_series_writer.hpp"

namespace quicksand::io {
namespace {

void register_into(Registrar& r) {
  r.add<Writer, LammpsDataWriter>({"lammps_data", "free particles as a LAMMPS data file (a bed for the next stage)",
                                   plugin_schemas::schema("writer/lammps_data"), {}});
  r.add<Writer, TimeSeriesWriter>({"time_series", "whole-system scalars over time (CSV)",
                                   plugin_schemas::schema("writer/time_series"), {}});
  r.add<Writer, FluidProfilesWriter>({"fluid_profiles", "per-height profiles of the fluid grid (CSV)",
                                      plugin_schemas::schema("writer/fluid_profiles"), {}});
  r.add<Writer, FluidMonitorWriter>({"fluid_monitor", "surface pressures, pressures at heights and fluxes over time (CSV)",
                                     plugin_schemas::schema("writer/fluid_monitor"), {}});
  r.add<Writer, ContactsWriter>({"contacts", "one row per touching contact: forces, spring, sliding (CSV)",
                                 plugin_schemas::schema("writer/contacts"), {}});
  r.add<Writer, PressureSliceWriter>({"pressure_slice", "excess pore pressure and p/E on a vertical x-z section (CSV)",
                                      plugin_schemas::schema("writer/pressure_slice"), {}});
}

const PluginDescriptor descriptor = make_plugin_descriptor("io_text", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::io

QUICKSAND_EXPORT_PLUGIN(quicksand::io::descriptor)
