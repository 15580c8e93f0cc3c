#include "case_state.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>

#include "../output_folder.hpp"
#include "slurm_launcher.hpp"

namespace quicksand::cli::study {

namespace fs = std::filesystem;
using nlohmann::json;

std::string recorded_status(const fs::path& output) {
  std::ifstream in(output / "resolved.json");
  if (!in) return "";
  try {
    return json::parse(in)["provenance"].value("status", "");
  } catch (const std::exception&) {
    return "";
  }
}

std::optional<fs::path> last_checkpoint(const fs::path& output) {
  std::optional<fs::path> last;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(output / "checkpoints", ec))
    if (e.path().filename().string().rfind("step_", 0) == 0 && (!last || e.path() > *last))
      last = e.path();
  return last;
}

fs::path job_folder(const StudyCase& c) { return c.output / "slurm"; }

std::string job_name(const StudyCase& c) { return "quicksand:" + c.stage + "/" + c.name; }

namespace {
std::optional<std::string> recorded_job(const StudyCase& c) {
  std::ifstream in(job_folder(c) / "job_id");
  std::string id;
  if (in >> id) return id;
  return std::nullopt;
}
}  // namespace

std::optional<std::string> job_in_queue(const StudyCase& c) {
  if (!fs::exists(job_folder(c)) || !slurm::available()) return std::nullopt;
  if (const auto id = recorded_job(c)) {
    const QueueState q = slurm::queue_state(*id);
    if (q.kind == QueueState::Kind::queued || q.kind == QueueState::Kind::running) return id;
  }
  return slurm::find_job(job_name(c), job_folder(c));
}

CaseState case_state(const StudyCase& c) {
  const std::string status = recorded_status(c.output);
  if (status == "completed") return {"done", ""};
  if (status == "diverged") return {"done", "diverged"};
  if (const auto id = job_in_queue(c)) {
    const QueueState q = slurm::queue_state(*id);
    return {q.kind == QueueState::Kind::running ? "running" : "queued",
            fmt::format("job {} {}", *id, q.word)};
  }
  if (const long pid = live_lock_owner(c.output)) return {"running", fmt::format("pid {}", pid)};
  std::string job;
  if (const auto id = recorded_job(c); id && slurm::available()) {
    const std::string end = slurm::final_state(*id);
    job = fmt::format("job {}{}", *id, end.empty() ? "" : " " + end);
  }
  const auto with_job = [&job](std::string text) {
    return job.empty() ? text : text.empty() ? job : text + ", " + job;
  };
  if (status == "failed") return {"failed", with_job("")};
  if (status == "interrupted" ||
      status == "running") {  // "running" with no live run: it was killed
    const auto from = last_checkpoint(c.output);
    return {"interrupted", with_job(from ? "resumes from " + from->filename().string()
                                         : "restarts from its start")};
  }
  if (fs::exists(c.output.string() + ".log"))
    return {"failed", with_job("no run record: see " + c.output.string() + ".log")};
  return {"pending", job};
}

void print_status(const StudyPlan& plan, std::ostream& out) {
  std::map<std::string, int> counts;
  out << "study " << plan.file.string() << " -> " << plan.output.string() << "\n";
  for (const auto& stage : plan.stages) {
    out << "\nstage " << stage.name << "\n";
    for (const auto& c : stage.cases) {
      const CaseState s = case_state(c);
      ++counts[s.word];
      out << fmt::format("  {:<32} {}{}\n", c.name, s.word,
                         s.detail.empty() ? "" : " (" + s.detail + ")");
    }
  }
  out << "\n";
  bool first = true;
  for (const char* word : {"done", "running", "queued", "interrupted", "failed", "pending"})
    if (counts[word] > 0) out << (first ? "" : ", ") << counts[word] << " " << word, first = false;
  out << "\n";
}

}  // namespace quicksand::cli::study
