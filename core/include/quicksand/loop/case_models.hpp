#pragma once
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quicksand/config/case_validator.hpp"
#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/interfaces/boundary_controller.hpp"
#include "quicksand/interfaces/contact_model.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/interfaces/fluid_solver.hpp"
#include "quicksand/interfaces/particle_grid_coupling.hpp"
#include "quicksand/interfaces/particle_source.hpp"
#include "quicksand/interfaces/writer.hpp"
#include "quicksand/registry.hpp"

namespace quicksand {

/// A sampled model's "failure_snapshots" (schemas/case.schema.json): snapshots before, during
/// and after the run's first failure window (docs/snapshot_triggers.md).
struct FailureSnapshots {
  std::optional<std::size_t> probe;  ///< index in /probes of the probe whose windows count; none: the first that publishes them
  double lead = 0;         ///< pre-failure: this long before the window's start (its local maximum), s
  double lag = 0;          ///< post-failure: this long after the window's end (its local minimum), s
  std::size_t buffer = 0;  ///< most states kept for the pre-failure snapshot
  bool regular = false;    ///< also write on the model's every/at schedule (writers; probes always sample)
};

/// A model sampled at a fixed interval of simulated time, at every DEM step (every = 0), or at
/// listed times only (`at` not empty).
template <class I>
struct Scheduled {
  std::shared_ptr<I> model;
  double every = 0;  ///< s; 0: every DEM step
  std::vector<double> at;  ///< listed sampling times, s, ascending (replaces `every` when not empty)
  std::string pointer;  ///< where it sits in the case, for messages
  std::string type;     ///< its registered type name
  std::optional<FailureSnapshots> failure;  ///< its "failure_snapshots", if any
};

/// The box whose particles a source inserts frozen (its "freeze" key), m; unbounded where the
/// case gives no corner.
struct FreezeBox {
  std::array<double, 3> lower = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity()};
  std::array<double, 3> upper = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::infinity()};
};

/// The models a case selects, built from their validated parameters.
struct CaseModels {
  std::vector<std::shared_ptr<ParticleSource>> sources;
  std::vector<std::string> source_pointers;  ///< where each source sits in the case, for messages
  std::vector<std::optional<FreezeBox>> source_freezes;  ///< each source's "freeze" box, if any
  std::shared_ptr<ContactModel> contact;
  std::shared_ptr<DragLaw> drag;
  std::shared_ptr<FluidSolver> fluid;
  std::shared_ptr<ParticleGridCoupling> coupling;
  std::vector<std::shared_ptr<BoundaryController>> controllers;
  std::vector<std::string> controller_pointers;  ///< where each controller sits in the case
  std::vector<Scheduled<AnalysisProbe>> probes;
  std::vector<Scheduled<Writer>> writers;
};

/// Builds every selected model; a model that refuses its parameters (ParameterError) becomes a
/// ConfigError at its JSON pointer in `source`.
CaseModels build_models(const ValidatedCase& validated, const Registry& registry,
                        const std::string& source);

}  // namespace quicksand
