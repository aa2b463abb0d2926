#include "hopsim/study/study_runner.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "hopsim/core/errors.hpp"
#include "hopsim/study/case_run.hpp"
#include "hopsim/study/study_csv.hpp"
#include "hopsim/study/study_table.hpp"
#include "study_test_support.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

// Three one-second cases of the 2D monopod; ensembles of `perturb` runs when > 0.
Study three_cases(int perturb = 0) {
  return parse_study("[study]\nprogram = \"monopod\"\nduration_s = 1.0\nperturb = " + std::to_string(perturb) +
                         "\n[[case]]\nid = \"a\"\ncontroller.ks = 2000.0\n"
                         "[[case]]\nid = \"b\"\ncontroller.ks = 2500.0\n"
                         "[[case]]\nid = \"c\"\ncontroller.ks = 3000.0\n",
                     "three.toml");
}

class Sweep : public test::StudyDirectory {
 protected:
  SweepOptions options(const std::string& name, int jobs = 1) const {
    SweepOptions o;
    o.out_path = (dir_ / name).string();
    o.jobs = jobs;
    return o;
  }
  fs::path file(const std::string& name) const { return dir_ / name; }
};

TEST_F(Sweep, WritesEachCasesRowInCaseOrderThenTheReport) {
  const Study study = three_cases();
  const SweepResult result = run_sweep(study, options("s.csv"), nullptr);
  EXPECT_EQ(result.cases, 3u);
  EXPECT_EQ(result.runs, 3);
  EXPECT_EQ(result.resumed, 0u);
  EXPECT_FALSE(result.interrupted);
  EXPECT_EQ(result.written, (std::vector<std::string>{file("s.csv").string(), file("s.md").string()}));
  EXPECT_FALSE(fs::exists(file("s.csv.partial")));
  EXPECT_TRUE(fs::exists(file("s.md")));
  // Each row is what the table makes of the case's run.
  const StudyTable table(study);
  CsvTable expected{table.header(), {}};
  long steps = 0;
  for (size_t i = 0; i < 3; ++i) {
    const Summary summary = run_study_case(study, i, 0);
    steps += static_cast<long>(summary.number("steps"));
    expected.rows.push_back(table.make_row(i, {summary}));
  }
  EXPECT_EQ(result.steps, steps);
  EXPECT_EQ(result.stable, count_stable(table.header(), expected.rows));
  const CsvTable written = read_csv(file("s.csv").string());
  EXPECT_EQ(written.header, expected.header);
  EXPECT_EQ(test::without_timing(written), test::without_timing(expected));
}

TEST_F(Sweep, WorkerProcessesGiveTheRowsOneProcessGives) {
  const Study study = three_cases(2);
  const SweepResult one = run_sweep(study, options("one.csv", 1), nullptr);
  const SweepResult three = run_sweep(study, options("three.csv", 3), nullptr);
  EXPECT_EQ(one.runs, 6);
  EXPECT_EQ(three.runs, 6);
  EXPECT_EQ(three.steps, one.steps);
  test::expect_same_results(file("one.csv"), file("three.csv"));
}

TEST_F(Sweep, ARerunResumesWhatTheCsvAndThePartialFileHold) {
  const Study study = three_cases();
  ASSERT_EQ(run_sweep(study, options("whole.csv"), nullptr).runs, 3);
  const CsvTable whole = read_csv(file("whole.csv").string());
  // A sweep that finished case a, and one killed after case c.
  test::write_text(file("r.csv"), csv_text(whole.header, {whole.rows[0]}));
  test::write_text(file("r.csv.partial"), csv_text(whole.header, {whole.rows[2]}) + "b,1,25");
  const SweepResult resumed = run_sweep(study, options("r.csv"), nullptr);
  EXPECT_EQ(resumed.resumed, 2u);
  EXPECT_EQ(resumed.runs, 1);
  EXPECT_EQ(read_csv(file("r.csv").string()).rows[0], whole.rows[0]);  // kept as it was, timing and all
  test::expect_same_results(file("r.csv"), file("whole.csv"));

  const SweepResult again = run_sweep(study, options("r.csv"), nullptr);
  EXPECT_EQ(again.resumed, 3u);
  EXPECT_EQ(again.runs, 0);
  SweepOptions restart = options("r.csv");
  restart.restart = true;
  EXPECT_EQ(run_sweep(study, restart, nullptr).runs, 3);
}

TEST_F(Sweep, RowsOfOtherSettingsAreRunAgain) {
  ASSERT_EQ(run_sweep(three_cases(), options("s.csv"), nullptr).runs, 3);
  Study longer = three_cases();
  set_study_duration(longer, 1.5);
  EXPECT_EQ(run_sweep(longer, options("s.csv"), nullptr).runs, 3);
}

TEST_F(Sweep, EarlierResultsWithOtherColumnsAreNotOverwritten) {
  test::write_text(file("s.csv"), "case,index,something else\na,0,1\n");
  try {
    run_sweep(three_cases(), options("s.csv"), nullptr);
    FAIL() << "overwrote them";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--restart"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::slurp(file("s.csv")), "case,index,something else\na,0,1\n");
  EXPECT_FALSE(fs::exists(file("s.csv.partial")));
}

TEST_F(Sweep, AStopKeepsThePartialFileAndWritesNothingElse) {
  for (int jobs : {1, 2}) {
    const std::sig_atomic_t stop = SIGTERM;
    const std::string name = "stopped" + std::to_string(jobs) + ".csv";
    const SweepResult result = run_sweep(three_cases(), options(name, jobs), &stop);
    EXPECT_TRUE(result.interrupted) << jobs;
    EXPECT_EQ(result.runs, 0) << jobs;
    EXPECT_EQ(result.written, std::vector<std::string>{file(name + ".partial").string()}) << jobs;
    EXPECT_EQ(read_csv(file(name + ".partial").string()).header, StudyTable(three_cases()).header());
    EXPECT_FALSE(fs::exists(file(name))) << jobs;
  }
}

TEST_F(Sweep, AShardRunsEveryNthCaseAndLeavesTheReportToTheMerge) {
  SweepOptions shard = options("s.1-of-2.csv");
  shard.shard_index = 1;
  shard.shard_count = 2;
  const SweepResult result = run_sweep(three_cases(), shard, nullptr);
  EXPECT_EQ(result.cases, 1u);
  EXPECT_EQ(result.written, std::vector<std::string>{file("s.1-of-2.csv").string()});
  const CsvTable written = read_csv(file("s.1-of-2.csv").string());
  ASSERT_EQ(written.rows.size(), 1u);
  EXPECT_EQ(written.rows[0][0], "b");
}

}  // namespace
}  // namespace hopsim
