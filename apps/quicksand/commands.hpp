#pragma once
#include <string>
#include <vector>

namespace quicksand::cli {

/// Each subcommand takes its own arguments (after the command word) and returns the exit code.
int run_command(const std::vector<std::string>& args);
int validate_command(const std::vector<std::string>& args);
int plugins_command(const std::vector<std::string>& args);
int describe_command(const std::vector<std::string>& args);
int schema_command(const std::vector<std::string>& args);
int bench_command(const std::vector<std::string>& args);
int study_command(const std::vector<std::string>& args);
/// Runs the figures package's cli.py (Python) with the arguments; returns only if it cannot start.
int figures_command(const std::vector<std::string>& args);
/// Runs the figures package's plot_cli.py (any column against any other over a study's cases).
int plot_command(const std::vector<std::string>& args);

}  // namespace quicksand::cli
