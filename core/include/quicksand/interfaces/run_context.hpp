#pragma once
#include <filesystem>

#include "quicksand/interfaces/run_events.hpp"
#include "quicksand/io/output_files.hpp"

namespace quicksand {

/// What a model may know about the run it is part of.
struct RunContext {
  std::filesystem::path output_dir;  ///< folder the run writes into; exists during initialize()
  bool restarted = false;            ///< the state comes from a checkpoint: keep its fields
  /// The run's output files: open series and streams and write whole files through it, so that
  /// every write is checked, series are flushed at checkpoints and resume whole on a restart.
  io::OutputFiles* files = nullptr;
  /// Where models publish events (failure news) for the loop and the other models; null outside
  /// a run (a model must accept that).
  RunEvents* events = nullptr;
};

}  // namespace quicksand
