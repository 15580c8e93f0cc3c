#pragma once
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quicksand::io {

/// An output that could not be written (a full disk, an I/O error, a file system that refused it):
/// the run ends "failed" with this message, never "completed".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `bytes` to `file` under a temporary name in the same folder, then renames it into place,
/// so that the file is either its old whole self or its new whole self. `durable` also syncs the
/// data to the disk before the rename (checkpoints). Throws OutputError.
void write_file_atomically(const std::filesystem::path& file, std::string_view bytes, bool durable = false);

/// Where a restarted run resumes its series: the checkpoint's time and half a DEM step (s), and
/// the folder of the run that wrote the checkpoint (the output folder itself when resuming in place).
struct SeriesResume {
  double time = 0;       ///< s: rows up to this time were written before the checkpoint
  double half_step = 0;  ///< s: rows with time below time + half_step are kept
  std::filesystem::path earlier_folder;
};

/// The name of the marker file that makes a folder a quicksand output folder; it lists, one per
/// line, every file quicksand wrote there (what --overwrite may delete).
inline constexpr const char* output_marker = ".quicksand-output";

/// The files of one run's output folder, owned by the core so that every write is checked, every
/// series is flushed at each checkpoint, and each file is recorded in the folder's marker.
/// Models reach it through RunContext::files.
class OutputFiles {
 public:
  /// The files under `root`; with `discard`, nothing is written (every rank of a decomposed run
  /// but rank 0: their series go to /dev/null, whole files nowhere).
  explicit OutputFiles(std::filesystem::path root, bool discard = false);
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  const std::filesystem::path& root() const { return root_; }
  /// Opens a time series `name` (a CSV whose first column is the time in s) and writes `header`
  /// (without its newline). On a restart the rows written before the checkpoint (of the earlier
  /// folder's file with the same header) come first, so the file holds every row of the run.
  std::ostream& series(const std::string& name, const std::string& header);
  /// Opens `name` for writing from its start (a file that is not a time series).
  std::ostream& stream(const std::string& name);
  /// Writes a whole file `name` atomically (write_file_atomically) and records it.
  void write_file(const std::string& name, std::string_view bytes, bool durable = false);
  /// Records a file written some other way (relative to the root) in the marker.
  void record(const std::string& name);
  /// Flushes every open stream; throws OutputError naming the first that failed.
  void flush();
  /// Throws OutputError when a stream has failed since it was opened (a write the disk refused).
  void check() const;
  /// Flushes and closes every stream; throws OutputError when one failed.
  void close();

  /// Makes series() resume (set on a restart, before the models open their files).
  void resume(SeriesResume r) { resume_ = std::move(r); }
  /// The restart's resume point, if this run resumes one.
  const std::optional<SeriesResume>& resuming() const { return resume_; }
  /// Whether the run resumes in its earlier folder (a restart in place).
  bool resumes_in_place() const;

 private:
  struct Open {
    std::string name;
    std::unique_ptr<std::ofstream> out;
  };
  std::ofstream& open(const std::string& name, std::ios::openmode mode);
  bool copy_rows_before_resume(const std::string& name, const std::string& header);

  std::filesystem::path root_;
  bool discard_ = false;
  std::vector<Open> open_;
  std::vector<std::string> recorded_;
  std::optional<SeriesResume> resume_;
};

/// The files a marker lists (relative paths without ".."), in the order written, once each.
std::vector<std::string> marked_outputs(const std::filesystem::path& folder);

}  // namespace quicksand::io
