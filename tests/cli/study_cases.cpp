#include "study_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace quicksand::test {

namespace fs = std::filesystem;
using nlohmann::json;

json stack(double duration, const json& controllers, bool with_sources) {
  json c = {
      {"run", {{"duration", duration}, {"gravity", {0, 0, 0}}, {"output", {{"progress", "none"}}}}},
      {"domain",
       {{"lower", {0, 0, 0}}, {"upper", {0.004, 0.004, 0.02}}, {"periodic", {true, true, false}}}},
      {"materials",
       {{"glass",
         {{"density", 2500},
          {"youngs_modulus", 1e8},
          {"poisson_ratio", 0.23},
          {"restitution", 0.5}}}}},
      {"plates",
       {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, -1}}, {"upper", {1, 1, 1e-3}}}}},
        {{"name", "top"}, {"region", {{"lower", {-1, -1, 7e-3}}, {"upper", {1, 1, 1}}}}}}},
      {"contact", {{"type", "hertz_mindlin"}}},
      {"controllers", controllers},
      {"probes", {{{"type", "shear"}, {"plate", "top"}, {"bottom", "bottom"}, {"every", 1e-4}}}}};
  if (with_sources)
    c["sources"] = {{{"type", "lattice"},
                     {"material", "glass"},
                     {"diameter", 1e-3},
                     {"counts", {4, 4, 8}},
                     {"frozen", true}}};
  return c;
}

json servo(double stress) {
  return {{"type", "servo_normal_stress"},
          {"plate", "top"},
          {"stress", {{"type", "constant"}, {"value", stress}}}};
}

json study_file() {
  return {{"jobs", 2},
          {"stages",
           {{{"name", "consolidate"}, {"case", "consolidate.json"}},
            {{"name", "calibrate"},
             {"case", "calibrate.json"},
             {"from", "stage:consolidate"},
             {"reset", {"shear"}},
             {"matrix", {{"sigma_n", {5000, 10000}}}},
             {"set", {{"/controllers/0/stress/value", "= sigma_n"}}},
             {"mohr_coulomb", true}},
            {{"name", "hold"},
             {"case", "hold.json"},
             {"from", "stage:calibrate"},
             {"reset", {"shear"}},
             {"matrix", {{"ratio", {0.5, 0.8}}, {"sigma_n", {5000, 10000}}}},
             {"set",
              {{"/controllers/0/stress/value", "= sigma_n"},
               {"/controllers/1/stress/value", "= ratio * tau_ss(sigma_n)"}}}}}}};
}

void write_cases(const TempDir& dir) {
  dir.write("consolidate.json", stack(0.002, json::array({servo(10000)}), true));
  dir.write("calibrate.json",
            stack(0.004,
                  json::array({servo(10000),
                               {{"type", "shear_velocity"},
                                {"plate", "top"},
                                {"velocity", {{"type", "constant"}, {"value", 0.01}}}}}),
                  false));
  json hold = stack(0.002,
                    json::array({servo(10000),
                                 {{"type", "shear_stress"},
                                  {"plate", "top"},
                                  {"stress", {{"type", "constant"}, {"value", 0}}}}}),
                    false);
  hold["run"]["checkpoint"] = {{"every", 0.0005}};
  dir.write("hold.json", hold);
  dir.write("study.json", study_file());
}

std::vector<std::string> log_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

int count(const std::vector<std::string>& lines, const std::string& what) {
  int n = 0;
  for (const auto& l : lines) n += l.find(what) != std::string::npos;
  return n;
}

void expect_same_summaries(const fs::path& a_file, const fs::path& b_file, double relative) {
  auto rows = [](const fs::path& file) {
    std::vector<std::vector<std::string>> cells;
    std::istringstream in(read_file(file));
    for (std::string line; std::getline(in, line);) {
      cells.emplace_back();
      std::istringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.back().push_back(cell);
    }
    return cells;
  };
  const auto a = rows(a_file), b = rows(b_file);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 5u);
  for (std::size_t r = 0; r < a.size(); ++r) {
    ASSERT_EQ(a[r].size(), b[r].size()) << r;
    for (std::size_t c = 0; c < a[r].size(); ++c) {
      char* end = nullptr;
      const double x = std::strtod(a[r][c].c_str(), &end);
      if (end == a[r][c].c_str() || a[r][c].find("output") != std::string::npos)
        continue;  // names, folders
      EXPECT_NEAR(std::strtod(b[r][c].c_str(), nullptr), x, relative * std::abs(x) + 1e-12)
          << a[0][c] << " row " << r;
    }
  }
}

std::string study_logs(const fs::path& out) {
  std::string logs = read_file(out / "study.log");
  std::error_code ec;
  for (auto e = fs::recursive_directory_iterator(out, ec);
       !ec && e != fs::recursive_directory_iterator(); e.increment(ec))
    if ((e->path().extension() == ".log" && e->path().filename() != "study.log") ||
        e->path().extension() == ".out")
      logs += "\n== " + e->path().string() + "\n" + read_file(e->path());
  return logs;
}

}  // namespace quicksand::test
