#include "hopsim/study/study_report.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>

#include "hopsim/study/case_run.hpp"
#include "study_test_support.hpp"
#include "study_unit_support.hpp"

namespace hopsim {
namespace {

using test::run;
using test::StudyDirectory;
using test::two_cases;
namespace fs = std::filesystem;

// A 2 x 2 grid of the 2D monopod, ensembles of `perturb` runs when > 0.
Study grid(int perturb = 0) {
  return parse_study(
      "[study]\nprogram = \"monopod\"\nduration_s = 4.0\ntitle = \"Gains\"\nperturb = " + std::to_string(perturb) +
          "\n[grid]\ncontroller.ks = [2000.0, 3000.0]\n" + "controller.k1 = [60.0, 100.0]\n",
      "gains.toml");
}

// Rows of the grid's first three cases: stable with every condition, stable
// with the pitch off, fallen; the fourth case has no row.
std::vector<CsvRow> three_rows(const Study& study, const StudyTable& table) {
  const int runs = std::max(1, study.perturb_runs);
  auto runs_of = [&](bool fell, double pitch) {
    std::vector<Summary> all(static_cast<size_t>(runs), run(study, false, pitch));
    all.back() = run(study, fell, pitch);
    return all;
  };
  const double pitched = 2 * study.limits.pitch_mean_max_deg;
  return {table.make_row(0, runs_of(false, 0)), table.make_row(1, runs_of(false, pitched)),
          table.make_row(2, runs_of(true, 0))};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(StudyMarkdown, ACaseListHasParametersAsRowsAndCasesAsColumns) {
  const Study study = two_cases();
  const StudyTable table(study);
  const std::vector<CsvRow> rows{table.make_row(0, {run(study)}), table.make_row(1, {run(study, true, 6.1284)})};
  const std::string md = study_markdown(study, table, rows);
  const double apex = run(study).number("apex_median_m");
  char apex_text[32];
  std::snprintf(apex_text, sizeof apex_text, "%.3f", apex);
  const std::vector<std::string> lines_in_order{
      "# inline\n\n",
      "Study `inline`: monopod 2D, robot file `monopod2d.toml`, 4 s runs. Stable: 1 of 2 cases.\n\n",
      "| | soft | stiff |\n|---|---|---|\n",
      "| k_s (controller.ks) | 2000 | 3000 |\n",
      "| apex median (m) | " + std::string(apex_text) + " | " + apex_text + " |\n",
      "| pitch mean (deg) | 0.00 | 6.13 |\n",
      "| speed x (m/s) | - | - |\n",  // not in the runs
      "| leg settle time (s) | 0.200 | 0.200 |\n",
      "| fell at (s) | - | 2.50 |\n",
      "| **verdict** | **stable** | **fell** |\n",
      "| pitch_ok | yes | no |\n",
      "| hop_ok | yes | yes |\n",
      "| placement_ok | yes | yes |\n\n```\n" + condition_definitions(study.limits) + "```\n"};
  size_t at = 0;
  for (const auto& line : lines_in_order) {
    const size_t found = md.find(line, at);
    ASSERT_NE(found, std::string::npos) << "missing or out of order: " << line << "\nin\n" << md;
    at = found + line.size();
  }
  EXPECT_EQ(at, md.size());
}

TEST(StudyMarkdown, EnsemblesShowMeansAndFallFractions) {
  const Study study = two_cases(4);
  const StudyTable table(study);
  const std::vector<CsvRow> rows{table.make_row(0, {run(study), run(study), run(study), run(study, true)})};
  const std::string md = study_markdown(study, table, rows);
  EXPECT_TRUE(contains(md, ", ensembles of 4 runs (initial body rates perturbed by up to 0.02 rad/s, seeds 1..4)"))
      << md;
  EXPECT_TRUE(contains(md, "| mean leg settle time (s) | 0.200 |\n")) << md;
  EXPECT_TRUE(contains(md, "| fall fraction | 1/4 |\n")) << md;
  EXPECT_FALSE(contains(md, "fell at")) << md;
}

TEST(StudyMarkdown, ATwoAxisGridIsAVerdictMatrixLargestValuesAtTheTop) {
  const Study study = grid();
  const StudyTable table(study);
  const std::string md = study_markdown(study, table, three_rows(study, table));
  ASSERT_EQ(study.axes.size(), 2u);
  const GridAxis& across = study.axes[0];
  const GridAxis& down = study.axes[1];
  auto label = [](const std::string& key) {
    return key == "controller.ks" ? "k_s (controller.ks)" : "k_1 (controller.k1)";
  };
  // Case i sits at across value i / 2 and down value i % 2: the first axis varies slowest.
  const std::string matrix = "| " + std::string(label(down.key)) + " \\ " + label(across.key) + " | " +
                             across.values[0] + " | " + across.values[1] + " |\n|---|---|---|\n" + "| " +
                             down.values[1] + " | s |  |\n" + "| " + down.values[0] + " | S | F |\n\n" +
                             "S: stable, all three conditions met; s: stable, a condition not met; F: fell.\n\n";
  EXPECT_TRUE(contains(md, "# Gains\n\nStudy `gains`: monopod 2D")) << md;
  EXPECT_TRUE(contains(md, ". Stable: 2 of 3 cases.\n\n" + matrix + "```\n")) << md;
}

TEST(StudyMarkdown, AnEnsembleGridCountsTheFalls) {
  const Study study = grid(3);
  const StudyTable table(study);
  const std::string md = study_markdown(study, table, three_rows(study, table));
  EXPECT_TRUE(contains(md, " | S | F 1/3 |\n")) << md;
  EXPECT_TRUE(contains(md, "F: fell (falls/runs).")) << md;
}

// A PATH holding only a fake gnuplot (or none), for the map's tests.
class StabilityMap : public StudyDirectory {
 protected:
  void SetUp() override {
    StudyDirectory::SetUp();
    const char* path = std::getenv("PATH");
    saved_path_ = path ? path : "";
    fs::create_directories(dir_ / "bin");
  }
  void TearDown() override {
    ::setenv("PATH", saved_path_.c_str(), 1);
    StudyDirectory::TearDown();
  }
  // gnuplot as a shell script; the shell and the tools it needs stay on the PATH after bin/.
  void fake_gnuplot(const std::string& body) {
    const fs::path script = dir_ / "bin" / "gnuplot";
    test::write_text(script, "#!/bin/sh\n" + body);
    ::chmod(script.c_str(), 0755);
    ::setenv("PATH", ((dir_ / "bin").string() + ":" + saved_path_).c_str(), 1);
  }
  // gnuplot that keeps the script it is fed (bin/script.gp) and leaves an empty figure where it says.
  void script_keeping_gnuplot() {
    fake_gnuplot(
        "cat > \"$(dirname \"$0\")/script.gp\"\n"
        "out=$(sed -n 's/^set output \"\\(.*\\)\"$/\\1/p' \"$(dirname \"$0\")/script.gp\")\n"
        ": > \"$out\"\n");
  }
  void no_gnuplot() { ::setenv("PATH", (dir_ / "bin").string().c_str(), 1); }
  bool any_temporary() const {
    for (const auto& entry : fs::directory_iterator(dir_))
      if (contains(entry.path().filename().string(), ".tmp-")) return true;
    return false;
  }

  std::string saved_path_;
};

TEST_F(StabilityMap, GnuplotGetsTheCellsAndTheMapIsRenamedIntoPlace) {
  // Saves the script it is fed and writes a stand-in PNG where the script says.
  fake_gnuplot(
      "cat > \"$(dirname \"$0\")/script.gp\"\n"
      "out=$(sed -n 's/^set output \"\\(.*\\)\"$/\\1/p' \"$(dirname \"$0\")/script.gp\")\n"
      "printf 'not a png' > \"$out\"\n");
  const Study study = grid();
  const StudyTable table(study);
  const std::string png = (dir_ / "map.png").string();
  EXPECT_EQ(write_stability_map(study, table, three_rows(study, table), png), "");
  EXPECT_EQ(test::slurp(png), "not a png");
  EXPECT_FALSE(any_temporary());
  const std::string script = test::slurp(dir_ / "bin" / "script.gp");
  EXPECT_TRUE(contains(script, "set title \"Gains (4 s runs)\"\n")) << script;
  EXPECT_TRUE(contains(script, "set xrange [-0.5:1.5]\nset yrange [-0.5:1.5]\n")) << script;
  // Cells: across index, down index, colour (green: all conditions, light green: stable, red: fell).
  EXPECT_TRUE(contains(script, "$cells << EOD\n0 0 0x1a9850\n0 1 0xa6d96a\n1 0 0xd73027\nEOD\n")) << script;
  EXPECT_FALSE(contains(script, "some runs fell")) << script;  // single runs: all or nothing
  // The script is kept beside the map, drawing to the map itself.
  const std::string kept = test::slurp(dir_ / "map.gp");
  EXPECT_TRUE(contains(kept, "set output \"" + png + "\"\n")) << kept;
  EXPECT_EQ(kept.substr(kept.find("set title")), script.substr(script.find("set title")));
}

TEST_F(StabilityMap, EnsemblesWithSomeRunsFallenGetTheirOwnColour) {
  script_keeping_gnuplot();
  const Study study = grid(3);
  const StudyTable table(study);
  EXPECT_EQ(write_stability_map(study, table, three_rows(study, table), (dir_ / "map.png").string()), "");
  const std::string script = test::slurp(dir_ / "bin" / "script.gp");
  EXPECT_TRUE(contains(script, "\n1 0 0xfdae61\n")) << script;
  EXPECT_TRUE(contains(script, "title 'some runs fell'")) << script;
  EXPECT_TRUE(contains(script, "(4 s runs, ensembles of 3)")) << script;
}

TEST_F(StabilityMap, AFailingGnuplotIsAWarningAndLeavesNothing) {
  fake_gnuplot("cat > /dev/null\nexit 1\n");
  const Study study = grid();
  const StudyTable table(study);
  const std::string warning = write_stability_map(study, table, three_rows(study, table), (dir_ / "map.png").string());
  EXPECT_TRUE(contains(warning, "gnuplot failed")) << warning;
  EXPECT_FALSE(fs::exists(dir_ / "map.png"));
  EXPECT_FALSE(fs::exists(dir_ / "map.gp"));
  EXPECT_FALSE(any_temporary());
}

TEST_F(StabilityMap, NoGnuplotIsAWarningThatSaysHowToGetIt) {
  no_gnuplot();
  const Study study = grid();
  const StudyTable table(study);
  const std::string warning = write_stability_map(study, table, three_rows(study, table), (dir_ / "map.png").string());
  EXPECT_TRUE(contains(warning, "gnuplot not found on PATH")) << warning;
  EXPECT_TRUE(contains(warning, "apt-get install gnuplot")) << warning;
  EXPECT_FALSE(fs::exists(dir_ / "map.png"));
}

TEST_F(StabilityMap, OnlyTwoAxisGridsHaveAMap) {
  no_gnuplot();
  const Study study = two_cases();
  const StudyTable table(study);
  EXPECT_EQ(write_stability_map(study, table, {table.make_row(0, {run(study)})}, (dir_ / "map.png").string()), "");
  EXPECT_FALSE(fs::exists(dir_ / "map.png"));
}

TEST_F(StabilityMap, ReportsAreTheMarkdownBesideTheCsvAndTheMapForAGrid) {
  no_gnuplot();
  const Study study = grid();
  const StudyTable table(study);
  const std::vector<CsvRow> rows = three_rows(study, table);
  const StudyReports without_gnuplot = write_study_reports(study, table, rows, (dir_ / "g.csv").string());
  EXPECT_EQ(without_gnuplot.written, std::vector<std::string>{(dir_ / "g.md").string()});
  ASSERT_EQ(without_gnuplot.warnings.size(), 1u);
  EXPECT_EQ(test::slurp(dir_ / "g.md"), study_markdown(study, table, rows));

  fake_gnuplot("out=$(sed -n 's/^set output \"\\(.*\\)\"$/\\1/p')\n: > \"$out\"\n");
  const StudyReports with_gnuplot = write_study_reports(study, table, rows, (dir_ / "g.csv").string());
  EXPECT_EQ(with_gnuplot.written, (std::vector<std::string>{(dir_ / "g.md").string(), (dir_ / "g.png").string(),
                                                            (dir_ / "g.gp").string()}));
  EXPECT_TRUE(with_gnuplot.warnings.empty());
  EXPECT_TRUE(fs::exists(dir_ / "g.png"));
}

// The 2D monopod told 0.3 and 0.6 m/s in both modes; the runs made by hand
// with the shortfall of the thesis's laws and tracking's near-exact speeds.
Study speed_grid(int perturb = 0) {
  return parse_study("[study]\nprogram = \"monopod\"\nduration_s = 4.0\ntitle = \"Speeds\"\nperturb = " +
                         std::to_string(perturb) +
                         "\n[grid]\ncontroller.track = [false, true]\ncommand.speed = [0.3, 0.6, 1.2]\n",
                     "speeds.toml");
}

// The first run of case `fallen` (if any) falls.
std::vector<CsvRow> speed_rows(const Study& study, const StudyTable& table, size_t fallen = 99) {
  const std::vector<double> achieved = {0.155, 0.31, 0.62, 0.299, 0.601};  // case order; tracking leaves out 1.2
  std::vector<CsvRow> rows;
  for (size_t i = 0; i < study.cases.size(); ++i) {
    std::vector<Summary> runs(static_cast<size_t>(std::max(1, study.perturb_runs)), run(study));
    if (i == fallen) runs.front() = run(study, true);
    for (size_t k = 0; k < runs.size(); ++k)
      runs[k].set(kAchievedSpeedKey, achieved[i] + (k % 2 ? 0.002 : -0.002) * (runs.size() > 1));
    rows.push_back(table.make_row(i, runs));
  }
  return rows;
}

TEST(StudyMarkdown, ASpeedStudyTablesCommandedAgainstAchievedAndWhatItLeftOut) {
  const Study study = speed_grid();
  const StudyTable table(study);
  const std::string md = study_markdown(study, table, speed_rows(study, table));
  EXPECT_TRUE(contains(md, "\n## Commanded vs achieved speed\n")) << md;
  EXPECT_TRUE(contains(md, "| command (m/s) | thesis mode | tracking mode |\n|---|---|---|\n"
                           "| 0.3 | 0.155 | 0.299 |\n| 0.6 | 0.310 | 0.601 |\n| 1.2 | 0.620 | - |\n"))
      << md;
  EXPECT_TRUE(contains(md, "Left out, beyond the mode's speed limit:\n\n- controller.track=true;command.speed=1.2: "
                           "command.speed must be within [-1.1, 1.1] m/s (controller.track_max_speed of"))
      << md;
}

TEST(StudyMarkdown, ASpeedEnsembleShowsTheSpreadAndTheFalls) {
  const Study study = speed_grid(2);
  const StudyTable table(study);
  const std::string md = study_markdown(study, table, speed_rows(study, table, 4));
  // +-0.002 about the mean over two runs: std 0.0028.
  EXPECT_TRUE(contains(md, "| 0.3 | 0.155 ± 0.003 | 0.299 ± 0.003 |\n")) << md;
  EXPECT_TRUE(contains(md, "| 0.6 | 0.310 ± 0.003 | 0.601 ± 0.003 (1/2 fell) |\n")) << md;
}

TEST(StudyMarkdown, AStudyWithoutCommandKeysHasNoSpeedSection) {
  const Study study = two_cases();
  const StudyTable table(study);
  EXPECT_EQ(table.column(kAchievedSpeedKey), std::string::npos);
  EXPECT_FALSE(contains(study_markdown(study, table, {table.make_row(0, {run(study)})}), "Commanded vs achieved"));
}

TEST_F(StabilityMap, ASpeedPlotHasALinePerModeAndTheIdealLine) {
  script_keeping_gnuplot();
  const Study study = speed_grid();
  const StudyTable table(study);
  const std::string png = (dir_ / "s.speed.png").string();
  EXPECT_EQ(write_speed_plot(study, table, speed_rows(study, table), png), "");
  const std::string script = test::slurp(dir_ / "bin" / "script.gp");
  EXPECT_TRUE(contains(script, "set title \"Speeds (4 s runs)\"\n")) << script;
  EXPECT_TRUE(contains(script, "set xrange [-0.06:1.26]\n")) << script;  // 0 to the top speed, 5 % either side
  // Blocks of commanded, achieved and its spread (none for single runs), one per mode.
  EXPECT_TRUE(contains(script, "$mode0 << EOD\n0.3 0.155 0\n0.6 0.31 0\n1.2 0.62 0\nEOD\n")) << script;
  EXPECT_TRUE(contains(script, "$mode1 << EOD\n0.3 0.299 0\n0.6 0.601 0\nEOD\n")) << script;
  EXPECT_TRUE(contains(script, "plot x with lines dt 2 lw 1.5 lc rgb '#808080' title 'achieved = commanded'"))
      << script;
  EXPECT_TRUE(contains(script, "$mode0 using 1:2:3 with yerrorlines")) << script;
  EXPECT_TRUE(contains(script, "title \"thesis mode\"")) << script;
  EXPECT_TRUE(contains(script, "title \"tracking mode\"")) << script;
  const Study ensemble = speed_grid(2);
  const StudyTable ensemble_table(ensemble);
  EXPECT_EQ(write_speed_plot(ensemble, ensemble_table, speed_rows(ensemble, ensemble_table), png), "");
  const std::string with_spread = test::slurp(dir_ / "bin" / "script.gp");
  EXPECT_TRUE(contains(with_spread, "mean ± std")) << with_spread;
  EXPECT_TRUE(contains(with_spread, " 0.0028284271")) << with_spread;  // the std of +-0.002 over two runs
  EXPECT_TRUE(fs::exists(dir_ / "s.speed.gp"));
}

TEST_F(StabilityMap, ReportsOfASpeedStudyAddTheSpeedPlotBesideTheMap) {
  fake_gnuplot("out=$(sed -n 's/^set output \"\\(.*\\)\"$/\\1/p')\n: > \"$out\"\n");
  const Study study = speed_grid();
  const StudyTable table(study);
  const StudyReports reports = write_study_reports(study, table, speed_rows(study, table), (dir_ / "s.csv").string());
  EXPECT_EQ(reports.written,
            (std::vector<std::string>{(dir_ / "s.md").string(), (dir_ / "s.png").string(), (dir_ / "s.gp").string(),
                                      (dir_ / "s.speed.png").string(), (dir_ / "s.speed.gp").string()}));
  EXPECT_TRUE(reports.warnings.empty());
}

}  // namespace
}  // namespace hopsim
