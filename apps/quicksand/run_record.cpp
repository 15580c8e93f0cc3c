#include "run_record.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "quicksand/abi.hpp"
#include "quicksand/version.hpp"

namespace quicksand::cli {

using nlohmann::json;

namespace {

json plugins_record(const Framework& framework) {
  json list = json::array();
  for (const auto& p : framework.plugins())
    list.push_back({{"name", p->name}, {"version", p->version}, {"library", p->library_path},
                    {"build_tag", p->build_tag}});
  return list;
}

json models_record(const CaseSession& session, const Framework& framework, json& citations) {
  json list = json::array();
  for (const auto& m : session.validated.models) {
    const RegisteredType* t = framework.registry().find(m.family, m.type);
    list.push_back({{"pointer", m.pointer}, {"family", std::string(traits(m.family).schema_folder)},
                    {"type", m.type}, {"plugin", t->plugin->name}, {"version", t->plugin->version},
                    {"citations", t->citations}});
    for (const auto& c : t->citations)
      if (std::find(citations.begin(), citations.end(), c) == citations.end()) citations.push_back(c);
  }
  return list;
}

// The fluid grid as built (null without a fluid).
json grid_record(const FluidGrid& g) {
  if (!g.active) return nullptr;
  const GridLayout& l = g.layout;
  return {{"cells", l.cells}, {"cell_size_m", l.cell_size}, {"requested_cell_size_m", l.requested},
          {"rounded", {l.rounded(0), l.rounded(1), l.rounded(2)}}};
}

json derived_record(const CoupledLoop& loop) {
  const auto& t = loop.time_steps();
  return {{"grid", grid_record(loop.state().fluid)}, {"dem_time_step_s", t.dem}, {"fluid_time_step_s", t.fluid}, {"dem_substeps", t.substeps},
          {"fluid_steps", t.fluid_steps}, {"neighbour_skin_m", t.skin},
          {"neighbour_builds", loop.neighbour_builds()}, {"particles", loop.particles_in_run()},
          {"end_time_s", loop.state().step.time}, {"stopped_at_rest", loop.stopped_at_rest()},
          {"stop_reason", loop.stop_reason()},
          {"threads", {{"used", loop.threads().threads}, {"cores_available", loop.threads().cores_available},
                       {"from", loop.threads().source}}},
          {"ranks", loop.decomposition() ? json{{"count", loop.state().comm.size()}, {"bricks", loop.decomposition()->bricks()}}
                                         : json{{"count", 1}, {"bricks", {1, 1, 1}}}}};
}

}  // namespace

json resolved_record(const CaseSession& session, const Framework& framework, const std::string& command_line,
                     const std::string& status) {
  json record = session.validated.resolved;
  json citations = json::array();
  json overrides = json::array();
  for (const auto& o : session.overrides) overrides.push_back(o.text);
  record["provenance"] = {
      {"quicksand_version", std::string(version())},
      {"source_revision", std::string(source_revision())},
      {"build_tag", QUICKSAND_BUILD_TAG},
      {"case_file", std::filesystem::absolute(session.file).string()},
      {"command_line", command_line},
      {"overrides", overrides},
      {"written_utc", fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr)))},
      {"status", status},
      {"plugins", plugins_record(framework)},
      {"models", models_record(session, framework, citations)},
      {"citations", citations},
      {"derived", derived_record(*session.loop)},
  };
  return record;
}

void write_resolved(io::OutputFiles& files, const json& record) { files.write_file("resolved.json", record.dump(2) + "\n"); }

void write_timing(io::OutputFiles& files, const CoupledLoop& loop) { files.write_file("timing.txt", loop.timer().table()); }

}  // namespace quicksand::cli
