#pragma once
#include <filesystem>

namespace quicksand::cli {

/// Console logging to stderr: info, or debug with `verbose`.
void log_to_console(bool verbose);
/// Adds `file` (debug level) to the console logger, for the run's log.
void also_log_to(const std::filesystem::path& file);

}  // namespace quicksand::cli
