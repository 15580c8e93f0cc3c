#pragma once
#include <filesystem>

namespace quicksand {

/// What a model may know about the run it is part of.
struct RunContext {
  std::filesystem::path output_dir;  ///< folder the run writes into; exists during initialize()
  bool restarted = false;            ///< the state comes from a checkpoint: keep its fields
};

}  // namespace quicksand
