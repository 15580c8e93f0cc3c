#include "quicksand/loop/case_models.hpp"

#include <algorithm>

#include "quicksand/config/json_pointer.hpp"
#include "quicksand/errors.hpp"

namespace quicksand {

namespace {
template <class I>
Scheduled<I> scheduled(std::shared_ptr<I> model, const ModelSelection& m) {
  Scheduled<I> s{std::move(model), m.common.at("every").get<double>(), {}, m.pointer, m.type, std::nullopt};
  if (m.common.contains("at")) s.at = m.common["at"].get<std::vector<double>>();
  std::sort(s.at.begin(), s.at.end());
  if (m.common.contains("failure_snapshots")) {  // its defaults filled from the case schema
    const auto& f = m.common["failure_snapshots"];
    FailureSnapshots snapshots{std::nullopt, f.at("lead").get<double>(), f.at("lag").get<double>(),
                               f.at("buffer").get<std::size_t>(), f.at("regular").get<bool>()};
    if (f.contains("probe")) snapshots.probe = f["probe"].get<std::size_t>();
    s.failure = snapshots;
  }
  return s;
}

std::optional<FreezeBox> freeze_box(const ModelSelection& m) {
  if (!m.common.contains("freeze")) return std::nullopt;
  const auto& f = m.common["freeze"];
  FreezeBox box;
  if (f.contains("lower")) box.lower = f["lower"].get<std::array<double, 3>>();
  if (f.contains("upper")) box.upper = f["upper"].get<std::array<double, 3>>();
  return box;
}

template <class I>
std::shared_ptr<I> build(const ModelSelection& m, const Registry& registry, const std::string& source) {
  Parameters params(m.params, m.pointer);
  try {
    return registry.create<I>(m.type, params);
  } catch (const ParameterError& e) {
    Diagnostic d = e.diagnostic();
    d.pointer = m.pointer + d.pointer;
    throw ConfigError(source, {d});
  }
}
}  // namespace

CaseModels build_models(const ValidatedCase& validated, const Registry& registry,
                        const std::string& source) {
  CaseModels models;
  for (const auto& m : validated.models) {
    switch (m.family) {
      case Family::particle_source:
        models.sources.push_back(build<ParticleSource>(m, registry, source));
        models.source_pointers.push_back(m.pointer);
        models.source_freezes.push_back(freeze_box(m));
        break;
      case Family::contact_model:
        models.contact = build<ContactModel>(m, registry, source);
        break;
      case Family::drag_law:
        models.drag = build<DragLaw>(m, registry, source);
        break;
      case Family::fluid_solver:
        models.fluid = build<FluidSolver>(m, registry, source);
        break;
      case Family::particle_grid_coupling:
        models.coupling = build<ParticleGridCoupling>(m, registry, source);
        break;
      case Family::boundary_controller:
        models.controllers.push_back(build<BoundaryController>(m, registry, source));
        models.controller_pointers.push_back(m.pointer);
        break;
      case Family::analysis_probe:
        models.probes.push_back(scheduled(build<AnalysisProbe>(m, registry, source), m));
        break;
      case Family::writer:
        models.writers.push_back(scheduled(build<Writer>(m, registry, source), m));
        break;
    }
  }
  return models;
}

}  // namespace quicksand
