#include "stage_start.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "quicksand/errors.hpp"
#include "quicksand/loop/checkpoint.hpp"

namespace quicksand::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "none" : out;
}
}  // namespace

StageOptions recorded_start(const json& resolved, const fs::path& case_file) {
  StageOptions start;
  if (!resolved.contains("run") || !resolved["run"].contains("start")) return start;
  const json& s = resolved["run"]["start"];
  start.checkpoint = s.at("checkpoint").get<std::string>();
  if (start.checkpoint.is_relative())
    start.checkpoint = (fs::absolute(case_file).parent_path() / start.checkpoint).lexically_normal();
  start.resets = s.value("reset", std::vector<std::string>{});
  start.fnv1a_64 = s.value("fnv1a_64", "");
  start.source = case_file.string();
  return start;
}

StageOptions chosen_start(const StageOptions& command_line, const StageOptions& recorded) {
  if (command_line.empty()) return recorded;
  if (!recorded.empty())
    spdlog::warn("--from {} (resets: {}) replaces the start {} records at /run/start ({}, resets: {})",
                 command_line.checkpoint.string(), joined(command_line.resets), recorded.source,
                 recorded.checkpoint.string(), joined(recorded.resets));
  return command_line;
}

std::string content_hash(std::string_view bytes) { return fmt::format("{:016x}", fingerprint(bytes)); }

void check_recorded_hash(const StageOptions& start, std::string_view bytes) {
  if (start.fnv1a_64.empty()) return;
  const std::string actual = content_hash(bytes);
  if (actual == start.fnv1a_64) return;
  throw ConfigError(start.where(),
                    {{start.pointer("fnv1a_64"),
                      fmt::format("the checkpoint {} is not the file this case started from", start.checkpoint.string()),
                      {fmt::format("recorded FNV-1a 64 hash {}, its content now hashes to {}", start.fnv1a_64, actual),
                       "restore that file, or remove /run/start/fnv1a_64 to start from the file as it is now"}}});
}

json start_record(const StageOptions& start, const std::string& hash) {
  std::vector<std::string> resets;
  for (const auto& r : start.resets)
    if (std::find(resets.begin(), resets.end(), r) == resets.end()) resets.push_back(r);
  return {{"checkpoint", fs::absolute(start.checkpoint).lexically_normal().string()},
          {"fnv1a_64", hash},
          {"reset", resets}};
}

}  // namespace quicksand::cli
