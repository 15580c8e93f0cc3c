#pragma once
#include <filesystem>
#include <vector>

namespace quicksand::cli {

/// What a run does with its output folder, decided before anything is written.
enum class OutputMode {
  fresh,            ///< the folder does not exist (or is empty, but for a study's slurm/ job folder): created
  replace,          ///< --overwrite of an earlier run's folder: the files its marker lists are deleted
  resume_in_place,  ///< --restart from a checkpoint inside the folder: its outputs are kept and continued
};

/// Decides what the run does with `output`, or refuses (ConfigError at "--output DIR") the current
/// directory, a folder holding the case or one of its `inputs`, an existing folder without
/// --overwrite, a folder that is not a quicksand output (no marker), and one a live run is writing.
OutputMode check_output_folder(const std::filesystem::path& output, bool overwrite,
                               const std::vector<std::filesystem::path>& inputs,
                               const std::filesystem::path& restart);

/// Deletes the files the folder's marker lists (only those quicksand wrote), the folders among
/// their parents left empty, and the marker itself; other files stay.
void remove_marked_outputs(const std::filesystem::path& folder);

/// Deletes the temporary files (".NAME.tmpPID") a killed run left behind while it wrote a whole
/// file, where process PID is gone; a resumed or replacing run calls it.
void remove_stale_temporaries(const std::filesystem::path& folder);

/// The run's claim on its output folder: the file .quicksand.lock holding the owner's pid and
/// host name, created atomically; a stale lock (its process gone, or taken on another host) is
/// taken over. Released when destroyed.
class OutputLock {
 public:
  /// Takes the lock of `folder` (which exists); throws ConfigError when a live process holds it.
  explicit OutputLock(const std::filesystem::path& folder);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::filesystem::path file_;
};

/// The name of the lock file in an output folder.
inline constexpr const char* output_lock = ".quicksand.lock";

/// The pid of the live process of this host that holds `folder`'s lock, or 0 when none does (a
/// lock of another host counts as none: its pid cannot be checked from here).
long live_lock_owner(const std::filesystem::path& folder);

}  // namespace quicksand::cli
