// The study's stateless parts: the expression evaluator, the Mohr-Coulomb fit, the summary
// columns' reductions and JSON pointers, the summary table, and the SLURM launcher's batch script.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "study/expression.hpp"
#include "study/mohr_coulomb.hpp"
#include "study/slurm_launcher.hpp"
#include "study/summary_column.hpp"
#include "study/summary_table.hpp"

namespace quicksand::cli::study {
namespace {

// The full-size study's job: 4 nodes x 64 ranks, as docs/studies.md shows it. Every setting is
// an #SBATCH line; the ranks are spread evenly; srun gets the rank and thread counts itself (since
// SLURM 22.05 srun does not take --cpus-per-task from the job); the log path is quoted.
TEST(SlurmBatchScript, HoldsEverySettingAndStartsTheRanksWithSrun) {
  SlurmSettings s;
  s.partition = "compute", s.account = "geo42", s.time_limit = "12:00:00";
  s.nodes_per_case = 4, s.ranks_per_case = 256, s.threads_per_rank = 2;
  s.sbatch_args = {"--qos=long"};
  s.srun = "srun --mpi=pmix";
  const std::string text = batch_script(s, "quicksand:shear/sigma_n-20000", "/scratch/study/shear/sigma_n-20000/slurm",
                                        "/scratch/study/shear/it's.log", "quicksand run case.json");
  for (const char* line : {"#!/bin/sh\n", "#SBATCH --job-name=quicksand:shear/sigma_n-20000\n",
                           "#SBATCH --chdir=/scratch/study/shear/sigma_n-20000/slurm\n",
                           "#SBATCH --output=/scratch/study/shear/sigma_n-20000/slurm/slurm-%j.out\n", "#SBATCH --ntasks=256\n",
                           "#SBATCH --nodes=4\n", "#SBATCH --ntasks-per-node=64\n", "#SBATCH --cpus-per-task=2\n",
                           "#SBATCH --time=12:00:00\n", "#SBATCH --signal=TERM@120\n", "#SBATCH --partition=compute\n",
                           "#SBATCH --account=geo42\n", "#SBATCH --qos=long\n", "export OMP_NUM_THREADS=2\n",
                           "srun --mpi=pmix --ntasks=256 --cpus-per-task=2 quicksand run case.json > '/scratch/study/shear/it'\\''s.log' 2>&1\n",
                           "exit $code\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << " in\n" << text;
  // Unset settings leave no line: the partition's and the user's defaults apply.
  const std::string plain = batch_script(SlurmSettings{}, "j", "/d", "/d/l", "x");
  for (const char* absent : {"--partition", "--account", "--time", "--nodes", "--ntasks-per-node"})
    EXPECT_EQ(plain.find(absent), std::string::npos) << absent << " in\n" << plain;
  s.signal_before_limit = 0;
  EXPECT_EQ(batch_script(s, "j", "/d", "/d/l", "x").find("--signal"), std::string::npos);
}

TEST(StudyExpression, ArithmeticVariablesAndFunctions) {
  Scope s;
  s.numbers["ratio"] = 0.9;
  s.functions["tau_ss"] = [](double x) { return 100 + 0.4 * x; };
  EXPECT_DOUBLE_EQ(evaluate("0.9 * tau_ss(20000)", s), 0.9 * 8100);
  EXPECT_DOUBLE_EQ(evaluate(" ratio*(2 + 3) - -1 / 4", s), 0.9 * 5 + 0.25);
  EXPECT_DOUBLE_EQ(evaluate("1e3", s), 1000);
  EXPECT_THROW(evaluate("ratio * mu", s), std::invalid_argument);       // unknown variable
  EXPECT_THROW(evaluate("fit(3)", s), std::invalid_argument);           // unknown function
  EXPECT_THROW(evaluate("(1 + 2", s), std::invalid_argument);           // unbalanced
}

// The message evaluate() throws for `expression` ("" when it evaluates).
std::string refusal(const std::string& expression) {
  try {
    evaluate(expression, Scope{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(StudyExpression, NestingIsLimitedBeforeTheStackOverflows) {
  // 1e5 nested parentheses overflowed the recursive-descent parser's stack (SIGSEGV). A level
  // is a '(', a function call or a '-': 100 of them are allowed, the 101st is refused.
  EXPECT_DOUBLE_EQ(evaluate(std::string(100, '(') + "2" + std::string(100, ')'), Scope{}), 2);
  EXPECT_DOUBLE_EQ(evaluate(std::string(100, '-') + "2", Scope{}), 2);
  EXPECT_NE(refusal(std::string(101, '(') + "2" + std::string(101, ')')), "");
  const std::string deep = std::string(100000, '(') + "1" + std::string(100000, ')');
  EXPECT_NE(refusal(deep).find(": parentheses, function calls and signs are nested more than 100 deep"), std::string::npos);
  EXPECT_NE(refusal(std::string(100000, '-') + "1").find("nested more than 100 deep"), std::string::npos);
  // The expression is shown cut to 80 characters.
  const std::string shown = "in the expression \"" + std::string(80, '(') + "...\": parentheses, ";
  EXPECT_EQ(refusal(deep).substr(0, shown.size()), shown);
}

TEST(StudyExpression, NonFiniteValuesAreRefused) {
  // A value of inf or NaN would be written into the case as null.
  EXPECT_EQ(refusal("1e400"), "in the expression \"1e400\": its value is not a finite number");
  EXPECT_EQ(refusal("1 / 0"), "in the expression \"1 / 0\": its value is not a finite number");
}

TEST(MohrCoulombFit, ExactLineAndAResidual) {
  // tau = 150 + 0.45 sigma through four normal stresses: recovered exactly.
  const std::vector<double> sigma = {10000, 20000, 30000, 40000};
  std::vector<double> tau;
  for (const double s : sigma) tau.push_back(150 + 0.45 * s);
  const MohrCoulomb fit = fit_mohr_coulomb(sigma, tau);
  EXPECT_NEAR(fit.cohesion, 150, 1e-8);
  EXPECT_NEAR(fit.friction, 0.45, 1e-12);
  EXPECT_NEAR(fit.r2, 1.0, 1e-12);
  // +100, -100, +100, -100 Pa on top: their own slope is sum (x - 25 kPa) r / sum (x - 25 kPa)^2
  // = (-1500 + 500 + 500 - 1500) / 500 = -4 Pa per kPa, so mu = 0.45 - 0.004, and the intercept
  // moves by +0.004 x 25 kPa = +100 Pa.
  tau = {4650 + 100, 9150 - 100, 13650 + 100, 18150 - 100};
  const MohrCoulomb noisy = fit_mohr_coulomb(sigma, tau);
  EXPECT_NEAR(noisy.friction, 0.45 - 0.004, 1e-12);
  EXPECT_NEAR(noisy.cohesion, 150 + 100, 1e-8);
  EXPECT_LT(noisy.r2, 1.0);
  EXPECT_GT(noisy.r2, 0.999);
  EXPECT_THROW(fit_mohr_coulomb({20000, 20000}, {1, 2}), std::invalid_argument);
}

// v = t^2 sampled at t = 0, 1, 2, 3, 4 s.
Series squares() { return {{0, 1, 2, 3, 4}, {0, 1, 4, 9, 16}}; }

SummaryColumn declared(const nlohmann::json& d) {
  nlohmann::json full = d;
  full["name"] = "x", full["file"] = "f.csv";
  if (!full.contains("pointer") && !full.contains("column")) full["column"] = "v";
  return summary_column(full);
}

TEST(StudySummaryColumn, ReducesFinalMeanMinMaxOverWindows) {
  const Series s = squares();
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "final"}})), 16);
  // Trapezoidal mean of t^2 over the rows: (0.5 + 2.5 + 6.5 + 12.5) / 4 over [0, 4], 9 / 2 over [1, 3].
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "mean"}})), 5.5);
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "mean"}, {"from", 1}, {"to", 3}})), 4.5);
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "mean"}, {"from", 1.5}, {"to", 2.5}})), 4) << "one row: its value";
  EXPECT_TRUE(std::isnan(reduce_series(s, declared({{"reduce", "mean"}, {"from", 5}, {"to", 6}})))) << "no row in the window";
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "min"}, {"from", 1}})), 1);
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "max"}, {"to", 3}})), 9);
  EXPECT_TRUE(std::isnan(reduce_series(Series{}, declared({{"reduce", "final"}}))));
}

TEST(StudySummaryColumn, FirstTimeIsTheTimeOfTheFirstRowWhereTheConditionHolds) {
  const Series s = squares();
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "first_time"}, {"above", 5}})), 3);
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "first_time"}, {"above", 4}})), 3) << "strictly above";
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "first_time"}, {"below", 0.5}})), 0);
  EXPECT_DOUBLE_EQ(reduce_series(s, declared({{"reduce", "first_time"}, {"below", 2}, {"from", 0.5}})), 1) << "from the window's start";
  EXPECT_TRUE(std::isnan(reduce_series(s, declared({{"reduce", "first_time"}, {"above", 5}, {"to", 2.5}}))));
  EXPECT_TRUE(std::isnan(reduce_series(s, declared({{"reduce", "first_time"}, {"above", 100}})))) << "never";
}

TEST(StudySummaryColumn, RefusesKeysThatDoNotFitTogether) {
  auto refused = [](const nlohmann::json& d) {
    try {
      declared(d);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(refused({{"reduce", "first_time"}}).rfind("reduce:", 0), 0u) << "first_time without a condition";
  EXPECT_EQ(refused({{"reduce", "first_time"}, {"below", 1}, {"above", 2}}).rfind("reduce:", 0), 0u);
  EXPECT_EQ(refused({{"reduce", "final"}, {"above", 2}}).rfind("above:", 0), 0u);
  EXPECT_EQ(refused({{"reduce", "final"}, {"from", 1}}).rfind("from:", 0), 0u);
  EXPECT_EQ(refused({{"reduce", "mean"}, {"from", 2}, {"to", 1}}).rfind("to:", 0), 0u);
  EXPECT_EQ(refused({{"pointer", "/a"}, {"column", "v"}}).rfind("column/pointer:", 0), 0u);
  EXPECT_EQ(refused({{"pointer", "/a"}, {"reduce", "mean"}}).rfind("reduce:", 0), 0u);
  EXPECT_EQ(refused({{"pointer", "/a"}, {"reduce", "final"}}), "") << "final is what a pointer gives";
}

TEST(StudySummaryColumn, ReadsNumbersAtJsonPointers) {
  const auto doc = nlohmann::json::parse(R"({"slip_onset": {"time_s": 0.25}, "failed": true, "a/b": 1, "list": [5, 6]})");
  EXPECT_EQ(number_at(doc, "/slip_onset/time_s"), 0.25);
  EXPECT_EQ(number_at(doc, "/a~1b"), 1.0);
  EXPECT_EQ(number_at(doc, "/list/1"), 6.0);
  EXPECT_FALSE(number_at(doc, "/slip_onset/p_Pa")) << "absent";
  EXPECT_FALSE(number_at(doc, "/failed")) << "not a number";
  EXPECT_FALSE(number_at(doc, "slip_onset")) << "malformed";
  EXPECT_FALSE(number_at(doc, "/list/7"));
}

TEST(StudySummaryColumn, ReadsSeriesSkippingCutRowsAndNamesWhatIsMissing) {
  std::istringstream csv("time_s,v,w\n0,1,2\n1,3,4\n2,abc,5\n3\n4,9,1\n");
  std::string missing;
  const Series s = read_series(csv, declared({{"column", "v"}}), missing);
  EXPECT_EQ(missing, "");
  EXPECT_EQ(s.time, (std::vector<double>{0, 1, 4}));
  EXPECT_EQ(s.value, (std::vector<double>{1, 3, 9}));
  std::istringstream no_time("step,v\n10,1\n20,2\n");
  EXPECT_EQ(read_series(no_time, declared({{"column", "v"}}), missing).time, (std::vector<double>{10, 20}))
      << "without time_s, the first column";
  std::istringstream other("time_s,v\n0,1\n");
  read_series(other, declared({{"column", "kinetic"}}), missing);
  EXPECT_EQ(missing, "no column 'kinetic' in f.csv");
  std::istringstream again("time_s,v\n0,1\n");
  missing.clear();
  read_series(again, declared({{"column", "v"}, {"time_column", "t"}}), missing);
  EXPECT_EQ(missing, "no time column 't' in f.csv");
}

TEST(StudySummaryColumn, EvaluatesFilesAndNeverThrowsForMissingOnes) {
  const auto dir = std::filesystem::temp_directory_path() / "quicksand_summary_column_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "f.csv") << "time_s,v\n0,1\n1,2\n";
  std::ofstream(dir / "f.json") << R"({"onset": {"time_s": 0.5}})";
  EXPECT_EQ(evaluate_column(declared({}), dir).value, 2);
  const auto pointer = summary_column({{"name", "t"}, {"file", "f.json"}, {"pointer", "/onset/time_s"}});
  EXPECT_EQ(evaluate_column(pointer, dir).value, 0.5);
  const auto absent = evaluate_column(declared({}), dir / "nowhere");
  EXPECT_TRUE(std::isnan(absent.value));
  EXPECT_EQ(absent.missing, "no file f.csv");
  const auto never = evaluate_column(declared({{"reduce", "first_time"}, {"above", 3}}), dir);
  EXPECT_EQ(never.missing, "v never above 3 in f.csv");
  const auto no_key = evaluate_column(summary_column({{"name", "t"}, {"file", "f.json"}, {"pointer", "/slip"}}), dir);
  EXPECT_EQ(no_key.missing, "no number at /slip in f.json");
  std::filesystem::remove_all(dir);
}

TEST(StudySummaryTable, CsvKeepsEveryColumnMarkdownOnlyTheFilledOnes) {
  SummaryTable t;
  const auto name = t.add_column("case", "case", true), filled = t.add_column("ke_J", "KE (J)"),
             empty = t.add_column("p_f_Pa", "p_f (Pa)"), kept = t.add_column("note", "note", true);
  t.add_row();
  t.set(name, "a", "a");
  t.add_row();
  t.set(name, "b", "b");
  t.set(filled, "1.5", "1.50");
  t.set(empty, "", "");
  std::ostringstream csv, md;
  t.write_csv(csv);
  t.write_markdown(md);
  EXPECT_EQ(csv.str(), "case,ke_J,p_f_Pa,note\na,,,\nb,1.5,,\n");
  EXPECT_EQ(md.str(), "| case | KE (J) | note |\n|---|---|---|\n| a |  |  |\n| b | 1.50 |  |\n");
  EXPECT_EQ(t.find("p_f_Pa"), empty);
  EXPECT_EQ(t.find("nothing"), t.columns());
  (void)kept;
}

}  // namespace
}  // namespace quicksand::cli::study
