#include "logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace quicksand::cli {

void log_to_console(bool verbose) {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  console->set_pattern("%^[%l]%$ %v");
  auto logger = std::make_shared<spdlog::logger>("quicksand", console);
  logger->set_level(spdlog::level::debug);
  spdlog::set_default_logger(logger);
}

void also_log_to(const std::filesystem::path& file, bool append) {
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), /*truncate=*/!append);
  sink->set_level(spdlog::level::debug);
  sink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  spdlog::default_logger()->sinks().push_back(sink);
  spdlog::default_logger()->flush_on(spdlog::level::info);
}

}  // namespace quicksand::cli
