#include "output_folder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "quicksand/errors.hpp"
#include "quicksand/io/output_files.hpp"

namespace quicksand::cli {

namespace fs = std::filesystem;

namespace {
// Whether `inner` is `outer` or lies below it (both made absolute and normal first).
bool inside(const fs::path& inner, const fs::path& outer) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(inner), ec), b = fs::weakly_canonical(fs::absolute(outer), ec);
  const fs::path rel = a.lexically_relative(b);
  return !rel.empty() && *rel.begin() != "..";
}

ConfigError refusal(const fs::path& output, const std::string& what, const std::string& hint) {
  return ConfigError("--output " + output.string(), {{"", what, {hint}}});
}

// Whether a folder is empty but for the subfolder "slurm" where a study's SLURM launcher keeps
// the case's job (its script, id and the scheduler's output), written before the run starts.
bool holds_only_its_job(const fs::path& folder) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().filename() != "slurm" || !e.is_directory()) return false;
  return !ec;
}

bool alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }
}  // namespace

namespace {
std::string this_host() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? name : "";
}
}  // namespace

long live_lock_owner(const fs::path& folder) {
  std::ifstream in(folder / output_lock);
  long pid = 0;
  if (!(in >> pid)) return 0;
  // A lock taken on another machine (a batch job on another node of a shared file system): its
  // pid means nothing here, and a job's run is resubmitted only once its job has left the queue.
  if (std::string host; (in >> host) && host != this_host()) return 0;
  return alive(pid) && pid != ::getpid() ? pid : 0;
}

OutputMode check_output_folder(const fs::path& output, bool overwrite, const std::vector<fs::path>& inputs,
                               const fs::path& restart) {
  std::error_code ec;
  if (fs::equivalent(output, fs::current_path(), ec))
    throw refusal(output, "refusing to write a run into the current directory", "choose a folder of its own with --output");
  for (const auto& input : inputs)
    if (inside(input, output))
      throw refusal(output, fmt::format("refusing to write a run into a folder that holds its input {}", input.string()),
                    "choose another --output: a run's folder holds only what the run writes");
  if (!fs::exists(output, ec) || (fs::is_directory(output, ec) && holds_only_its_job(output))) return OutputMode::fresh;
  if (!fs::is_directory(output, ec)) throw refusal(output, "the output path exists and is not a folder", "choose another --output");
  if (const long owner = live_lock_owner(output))
    throw refusal(output, fmt::format("a live run (pid {}) is writing this folder", owner),
                  "wait for it to end, or choose another --output");
  if (!restart.empty() && inside(restart, output)) return OutputMode::resume_in_place;
  if (!overwrite)
    throw refusal(output, "the output folder already exists", "choose another with --output, or pass --overwrite to replace it");
  if (!fs::exists(output / io::output_marker, ec))
    throw refusal(output, fmt::format("refusing to overwrite a folder that is not a quicksand output folder (it has no {})",
                                      io::output_marker),
                  "remove it yourself or choose another --output");
  return OutputMode::replace;
}

void remove_marked_outputs(const fs::path& folder) {
  std::error_code ec;
  for (const auto& name : io::marked_outputs(folder)) {
    const fs::path file = folder / name;
    if (fs::is_directory(fs::symlink_status(file, ec))) continue;  // files only: a folder goes when it is empty
    fs::remove(file, ec);
    for (fs::path dir = file.parent_path(); dir != folder && inside(dir, folder); dir = dir.parent_path())
      if (!fs::remove(dir, ec)) break;  // removes only an empty folder
  }
  fs::remove(folder / io::output_marker, ec);
}

void remove_stale_temporaries(const fs::path& folder) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto tmp = name.rfind(".tmp");
    if (name.front() != '.' || tmp == std::string::npos || tmp + 4 >= name.size()) continue;
    const std::string pid = name.substr(tmp + 4);
    if (pid.find_first_not_of("0123456789") == std::string::npos && !alive(std::stol(pid))) stale.push_back(it->path());
  }
  for (const auto& file : stale) fs::remove(file, ec);
}

OutputLock::OutputLock(const fs::path& folder) : file_(folder / output_lock) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      const std::string pid = std::to_string(::getpid()) + "\n" + this_host() + "\n";
      const bool ok = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
      ::close(fd);
      if (ok) return;
      break;
    }
    if (errno != EEXIST) break;
    if (const long owner = live_lock_owner(folder))
      throw refusal(folder, fmt::format("a live run (pid {}) is writing this folder", owner),
                    "wait for it to end, or choose another --output");
    spdlog::warn("{}: taking over the lock of a run that is gone", folder.string());
    ::unlink(file_.c_str());
  }
  throw refusal(folder, fmt::format("cannot create the lock file {}: {}", file_.string(), std::strerror(errno)),
                "check the folder's permissions and free space");
}

OutputLock::~OutputLock() { ::unlink(file_.c_str()); }

}  // namespace quicksand::cli
