#include "quicksand/io/output_files.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace quicksand::io {

namespace fs = std::filesystem;

namespace {
std::string system_error(const std::string& what, const fs::path& file) {
  return fmt::format("{} {}: {}", what, file.string(), std::strerror(errno));
}

// Writes all of `bytes` to the descriptor, retrying short writes and interruptions.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// A row's time: its first column; NaN when it does not start with a number.
double row_time(const std::string& row) {
  char* end = nullptr;
  const double t = std::strtod(row.c_str(), &end);
  return end == row.c_str() ? std::numeric_limits<double>::quiet_NaN() : t;
}

bool safe_relative(const fs::path& p) {
  if (p.empty() || p.is_absolute()) return false;
  return std::none_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; });
}
}  // namespace

void write_file_atomically(const fs::path& file, std::string_view bytes, bool durable) {
  const fs::path temp = file.parent_path() / fmt::format(".{}.tmp{}", file.filename().string(), ::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(system_error("cannot create", temp));
  const bool written = write_all(fd, bytes) && (!durable || ::fsync(fd) == 0);
  const std::string failure = written ? "" : system_error("cannot write", file);
  if (::close(fd) != 0 && written) {
    const std::string why = system_error("cannot write", file);
    ::unlink(temp.c_str());
    throw OutputError(why);
  }
  if (!written) {
    ::unlink(temp.c_str());
    throw OutputError(failure + " (the disk may be full)");
  }
  if (::rename(temp.c_str(), file.c_str()) != 0) {
    const std::string why = system_error("cannot rename into place", file);
    ::unlink(temp.c_str());
    throw OutputError(why);
  }
}

OutputFiles::OutputFiles(fs::path root, bool discard) : root_(std::move(root)), discard_(discard) {}

OutputFiles::~OutputFiles() {
  for (auto& f : open_) f.out->close();
}

bool OutputFiles::resumes_in_place() const {
  std::error_code ec;
  return resume_ && fs::equivalent(resume_->earlier_folder, root_, ec);
}

void OutputFiles::record(const std::string& name) {
  if (discard_) return;
  if (std::find(recorded_.begin(), recorded_.end(), name) != recorded_.end()) return;
  recorded_.push_back(name);
  std::ofstream marker(root_ / output_marker, std::ios::app);
  marker << name << "\n";
  if (!marker.flush()) throw OutputError(system_error("cannot record an output in", root_ / output_marker));
}

std::ofstream& OutputFiles::open(const std::string& name, std::ios::openmode mode) {
  for (auto& f : open_)
    if (f.name == name) return *f.out;
  if (discard_) {  // another rank writes this file
    open_.push_back({name, std::make_unique<std::ofstream>("/dev/null", mode)});
    return *open_.back().out;
  }
  const fs::path file = root_ / name;
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  record(name);
  auto out = std::make_unique<std::ofstream>(file, mode);
  if (!out->is_open()) throw OutputError(system_error("cannot create", file));
  open_.push_back({name, std::move(out)});
  return *open_.back().out;
}

std::ostream& OutputFiles::stream(const std::string& name) { return open(name, std::ios::out | std::ios::trunc); }

std::ostream& OutputFiles::series(const std::string& name, const std::string& header) {
  if (resume_ && !discard_ && copy_rows_before_resume(name, header)) return open(name, std::ios::out | std::ios::app);
  auto& out = open(name, std::ios::out | std::ios::trunc);
  out << header << "\n";
  return out;
}

// The earlier run's rows of `name` up to the resume time, header first, in a fresh file here;
// false when the earlier run has no such file or wrote it with another header.
bool OutputFiles::copy_rows_before_resume(const std::string& name, const std::string& header) {
  const fs::path earlier = resume_->earlier_folder / name;
  std::ifstream in(earlier);
  std::string line;
  if (!in || !std::getline(in, line)) return false;
  if (line != header) {
    spdlog::warn("{}: the earlier run wrote other columns; this run's rows start afresh at t = {:.6g} s",
                 earlier.string(), resume_->time);
    return false;
  }
  std::string kept = header + "\n";
  const double last = resume_->time + resume_->half_step;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // a last row without its newline was cut off mid-write
    if (!(row_time(line) < last)) break;
    kept += line;
    kept += '\n';
  }
  in.close();
  std::error_code ec;
  fs::create_directories((root_ / name).parent_path(), ec);
  write_file_atomically(root_ / name, kept);
  return true;
}

void OutputFiles::write_file(const std::string& name, std::string_view bytes, bool durable) {
  if (discard_) return;
  const fs::path file = root_ / name;
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  record(name);
  write_file_atomically(file, bytes, durable);
}

void OutputFiles::check() const {
  for (const auto& f : open_)
    if (f.out->fail())
      throw OutputError(fmt::format("cannot write {}: the file system refused a write (the disk may be full)",
                                    (root_ / f.name).string()));
}

void OutputFiles::flush() {
  for (auto& f : open_) f.out->flush();
  check();
}

void OutputFiles::close() {
  flush();
  for (auto& f : open_) {
    f.out->close();
    if (f.out->fail()) throw OutputError(fmt::format("cannot close {}", (root_ / f.name).string()));
  }
  open_.clear();
}

std::vector<std::string> marked_outputs(const fs::path& folder) {
  std::vector<std::string> files;
  std::ifstream in(folder / output_marker);
  for (std::string line; std::getline(in, line);)
    if (safe_relative(line) && std::find(files.begin(), files.end(), line) == files.end()) files.push_back(line);
  return files;
}

}  // namespace quicksand::io
