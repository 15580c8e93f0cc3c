#pragma once
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>

#include "study_plan.hpp"

namespace quicksand::cli::study {

/// A study's study.log, appended to by the driver's workers (each line whole).
class StudyLog {
 public:
  explicit StudyLog(const std::filesystem::path& file);
  /// "SECONDS EVENT STAGE/CASE running=N", and " job=ID ..." for a SLURM job; SECONDS from the
  /// driver's start.
  void line(const std::string& event, const StudyCase& c, int running, const std::string& job = "");
  /// A line about the study itself, as "# TEXT".
  void note(const std::string& text);

 private:
  std::ofstream out_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace quicksand::cli::study
