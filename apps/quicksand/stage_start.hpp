#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace quicksand::cli {

/// A stage to start from another run's checkpoint: given on the command line
/// (`quicksand run --from FILE --reset ...`) or recorded by the case under /run/start (as every
/// stage run's resolved.json does). Without a checkpoint the case starts from its sources.
struct StageOptions {
  std::filesystem::path checkpoint;  ///< the checkpoint file; empty: no stage
  std::vector<std::string> resets;   ///< "rotation", "shear"
  std::string fnv1a_64;              ///< the recorded content hash (16 hex digits); empty: not checked
  std::string source;                ///< where it was given, for messages: the case file; empty: the command line
  /// Whether the run starts from a checkpoint at all.
  bool empty() const { return checkpoint.empty(); }
  /// Where the start was given, as a ConfigError source: "--from FILE" or the case file.
  std::string where() const { return source.empty() ? "--from " + checkpoint.string() : source; }
  /// The JSON pointer of `key` of a recorded start ("/run/start/KEY"); "" for the command line.
  std::string pointer(const std::string& key) const { return source.empty() ? "" : "/run/start/" + key; }
};

/// The start `resolved` records under /run/start, its checkpoint made absolute against the
/// folder of `case_file`; an empty start when there is none.
StageOptions recorded_start(const nlohmann::json& resolved, const std::filesystem::path& case_file);

/// The start a run takes: the command line's when it gives --from (a warning says so when the
/// case records another: the command line wins, its resets with it), else the case's.
StageOptions chosen_start(const StageOptions& command_line, const StageOptions& recorded);

/// The FNV-1a 64-bit hash of a file's whole content, as 16 lowercase hex digits.
std::string content_hash(std::string_view bytes);

/// Throws ConfigError (naming the file, the recorded and the actual hash) when the start records
/// a hash and `bytes`, its checkpoint's content, hash to another.
void check_recorded_hash(const StageOptions& start, std::string_view bytes);

/// What resolved.json records under /run/start for a run started from `start`, whose
/// checkpoint's content hashed to `hash`: the absolute path, the hash and the resets.
nlohmann::json start_record(const StageOptions& start, const std::string& hash);

}  // namespace quicksand::cli
