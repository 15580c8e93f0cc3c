#pragma once
#include <filesystem>

namespace quicksand::cli {

/// Console logging to stderr: info, or debug with `verbose`.
void log_to_console(bool verbose);
/// Adds `file` (debug level) to the console logger, for the run's log; `append` keeps what an
/// earlier run wrote there (a restart in place).
void also_log_to(const std::filesystem::path& file, bool append = false);

}  // namespace quicksand::cli
