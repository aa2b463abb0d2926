// Running studies: results independent of --jobs and of sharding, a killed
// study resumed to the same table, ensembles, and the reports beside the CSV.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include "study_test_support.hpp"

extern char** environ;

namespace hopsim {
namespace {

using test::StudyDirectory;
namespace fs = std::filesystem;

size_t column(const CsvTable& t, const std::string& name) {
  auto it = std::find(t.header.begin(), t.header.end(), name);
  return it == t.header.end() ? std::string::npos : static_cast<size_t>(it - t.header.begin());
}

TEST_F(StudyDirectory, JobsDoNotChangeTheResults) {
  ASSERT_EQ(shell(hopsweep() + " thesis_table_3_3.toml --out one.csv --jobs 1 --perturb 0").exit_code, 0);
  ASSERT_EQ(shell(hopsweep() + " thesis_table_3_3.toml --out two.csv --jobs 2 --perturb 0").exit_code, 0);
  test::expect_same_results(dir_ / "one.csv", dir_ / "two.csv");
  const CsvTable t = read_csv((dir_ / "one.csv").string());
  ASSERT_EQ(t.rows.size(), 14u);
  EXPECT_EQ(t.rows.front()[0], "T3.3-orig");  // case order
  EXPECT_EQ(t.rows.back()[0], "T3.3-11");
}

TEST_F(StudyDirectory, EnsemblesDoNotDependOnJobsEither) {
  ASSERT_EQ(shell(hopsweep() + " thesis_table_3_2.toml --out one.csv --jobs 1 --perturb 3 --duration 4").exit_code, 0);
  ASSERT_EQ(shell(hopsweep() + " thesis_table_3_2.toml --out two.csv --jobs 2 --perturb 3 --duration 4").exit_code, 0);
  test::expect_same_results(dir_ / "one.csv", dir_ / "two.csv");
  const CsvTable t = read_csv((dir_ / "one.csv").string());
  for (const char* name :
       {"runs", "falls", "fall_fraction", "apex_median_m_mean", "apex_median_m_std", "pitch_mean_deg_std"})
    EXPECT_NE(column(t, name), std::string::npos) << name;
  for (const auto& row : t.rows) {
    EXPECT_EQ(row[column(t, "runs")], "3");
    // Verdict stable only with no fall in the ensemble.
    EXPECT_EQ(row[column(t, "verdict")] == "stable", row[column(t, "falls")] == "0") << row[0];
  }
}

// Starts hopsweep in the background, kills it with SIGKILL once the partial
// file holds some rows, reruns the same command and compares with a clean run.
TEST_F(StudyDirectory, AKilledStudyResumesToTheSameTable) {
  const std::string study = "thesis_figure_3_1.toml";
  const std::string partial = (dir_ / "killed.csv.partial").string();
  const std::string bin = hopsweep(), out = (dir_ / "killed.csv").string();
  std::vector<const char*> argv{bin.c_str(), study.c_str(), "--out", out.c_str(), "--jobs",
                                "2",         "--duration",  "20",    nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, bin.c_str(), nullptr, nullptr, const_cast<char* const*>(argv.data()), environ), 0);
  size_t rows_at_kill = 0;
  for (int i = 0; i < 2000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (fs::exists(partial)) {
      rows_at_kill = read_csv(partial).rows.size();
      if (rows_at_kill >= 30) break;
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study finished before it could be killed";
  ASSERT_FALSE(fs::exists(out));
  const CsvTable kept = read_csv(partial);
  ASSERT_GE(kept.rows.size(), 30u);
  ASSERT_LT(kept.rows.size(), 279u);
  for (const auto& row : kept.rows) ASSERT_EQ(row.size(), kept.header.size()) << "a torn row";
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the workers die with their parent

  const auto resumed = shell(bin + " " + study + " --out killed.csv --jobs 2 --duration 20");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("(" + std::to_string(kept.rows.size()) + " resumed)"), std::string::npos) << resumed.out;
  EXPECT_FALSE(fs::exists(partial));
  ASSERT_EQ(shell(bin + " " + study + " --out clean.csv --jobs 2 --duration 20").exit_code, 0);
  test::expect_same_results(dir_ / "killed.csv", dir_ / "clean.csv");
  // A rerun of a finished study runs nothing.
  const auto again = shell(bin + " " + study + " --out killed.csv --duration 20");
  EXPECT_NE(again.out.find("(279 resumed), 0 runs"), std::string::npos) << again.out;
}

TEST_F(StudyDirectory, FourShardsWithGnuParallelMergeToTheUnshardedRun) {
  if (!test::on_path("parallel")) GTEST_SKIP() << "GNU parallel is not installed";
  const std::string study = "thesis_figure_3_1.toml --duration 3 --jobs 1";
  const auto sharded =
      shell("parallel --halt now,fail=1 " + hopsweep() + " " + study + " --out fig.csv --shard {}/4 ::: 0 1 2 3");
  ASSERT_EQ(sharded.exit_code, 0) << sharded.err;
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(fs::exists(dir_ / ("fig." + std::to_string(k) + "-of-4.csv"))) << k;
  // Shards of a 3 s run are not the shipped 10 s study: merge --study says so unless told the same duration.
  const std::string shards =
      " merged.csv fig.3-of-4.csv fig.1-of-4.csv fig.0-of-4.csv fig.2-of-4.csv --study thesis_figure_3_1.toml";
  const auto refused = shell(hopsweep() + " merge" + shards);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_FALSE(fs::exists(dir_ / "merged.csv"));
  const auto merged = shell(hopsweep() + " merge" + shards + " --duration 3");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_TRUE(fs::exists(dir_ / "merged.md"));
  ASSERT_EQ(shell(hopsweep() + " " + study + " --out whole.csv").exit_code, 0);
  test::expect_same_results(dir_ / "merged.csv", dir_ / "whole.csv");
  EXPECT_EQ(read_csv((dir_ / "merged.csv").string()).rows.size(), 279u);

  // Slurm's job array variables pick the same shard.
  ASSERT_EQ(shell("SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=4 " + hopsweep() + " " + study + " --out slurm.csv")
                .exit_code,
            0);
  test::expect_same_results(dir_ / "slurm.1-of-4.csv", dir_ / "fig.1-of-4.csv");
}

TEST_F(StudyDirectory, MergeRefusesShardsThatDisagree) {
  const std::string study = "thesis_table_3_1.toml --duration 2 --perturb 0";
  ASSERT_EQ(shell(hopsweep() + " " + study + " --out a.csv").exit_code, 0);
  ASSERT_EQ(shell(hopsweep() + " " + study + " --out b.csv").exit_code, 0);
  EXPECT_EQ(shell(hopsweep() + " merge m.csv a.csv b.csv").exit_code, 0);  // the same rows twice agree
  std::string text = test::slurp(dir_ / "b.csv");
  text.replace(text.find(",stable,"), 8, ",fell,");
  test::write_text(dir_ / "b.csv", text);
  const auto result = shell(hopsweep() + " merge m2.csv a.csv b.csv");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("verdict"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir_ / "m2.csv"));
}

TEST_F(StudyDirectory, GridsGetAMarkdownMatrixAndAPngMap) {
  ASSERT_EQ(shell(hopsweep() + " thesis_figure_3_1.toml --out fig.csv --duration 2").exit_code, 0);
  const std::string md = test::slurp(dir_ / "fig.md");
  EXPECT_NE(md.find("| 8000 |"), std::string::npos);
  EXPECT_NE(md.find("pitch_ok"), std::string::npos);
  if (!test::on_path("gnuplot")) GTEST_SKIP() << "gnuplot is not installed: no map to check";
  const std::string png = test::slurp(dir_ / "fig.png");
  ASSERT_GE(png.size(), 8u) << "no map (is gnuplot installed?)";
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST_F(StudyDirectory, TablesGetTheThesisLayout) {
  ASSERT_EQ(shell(hopsweep() + " thesis_table_3_1.toml --out t.csv --duration 2").exit_code, 0);
  const std::string md = test::slurp(dir_ / "t.md");
  EXPECT_NE(md.find("| | T3.1-orig | T3.1-1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| m_s (slider.mass) | 0.7 | 1.4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("**verdict**"), std::string::npos);
  EXPECT_NE(md.find("| placement_ok |"), std::string::npos);
}

}  // namespace
}  // namespace hopsim
