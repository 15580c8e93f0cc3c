#include "study_log.hpp"

#include <fmt/format.h>

namespace quicksand::cli::study {

StudyLog::StudyLog(const std::filesystem::path& file)
    : out_(file, std::ios::app), start_(std::chrono::steady_clock::now()) {}

void StudyLog::line(const std::string& event, const StudyCase& c, int running,
                    const std::string& job) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  out_ << fmt::format("{:.3f} {} {}/{} running={}{}\n", t, event, c.stage, c.name, running,
                      job.empty() ? "" : " job=" + job)
       << std::flush;
}

void StudyLog::note(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  out_ << "# " << text << "\n" << std::flush;
}

}  // namespace quicksand::cli::study
