#include "hopsim/study/study_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "study_unit_support.hpp"

namespace hopsim {
namespace {

using test::run;
using test::two_cases;

std::string at(const StudyTable& table, const CsvRow& row, const std::string& column) {
  const size_t i = table.column(column);
  EXPECT_NE(i, std::string::npos) << column;
  return i == std::string::npos ? "" : row[i];
}

TEST(TimingColumns, AreTheWallClockOnesAndTheirEnsembleStatistics) {
  for (const char* name : {"wall_s", "steps_per_s", "realtime_factor", "wall_s_mean", "realtime_factor_std"})
    EXPECT_TRUE(is_timing_column(name)) << name;
  for (const char* name : {"steps", "duration_s", "apex_median_m", "fall_time_s", "case", "s_wall"})
    EXPECT_FALSE(is_timing_column(name)) << name;
}

TEST(StudyTable, SingleRunsHaveCaseParametersMetricsVerdictConditionsThenTiming) {
  const Study study = two_cases();
  const StudyTable table(study);
  const auto& h = table.header();
  ASSERT_GE(h.size(), 12u);
  EXPECT_EQ(std::vector<std::string>(h.begin(), h.begin() + 3),
            (std::vector<std::string>{"case", "index", "controller.ks"}));
  EXPECT_EQ(std::vector<std::string>(h.end() - 7, h.end()),
            (std::vector<std::string>{"verdict", "pitch_ok", "hop_ok", "placement_ok", "wall_s", "steps_per_s",
                                      "realtime_factor"}));
  for (const char* metric :
       {"robot", "duration_s", "fell", "apex_median_m", "apex_clearance_m", "placement_error_m", "leg_settle_s"})
    EXPECT_LT(table.column(metric), h.size() - 7) << metric;
  EXPECT_EQ(table.column("no such column"), std::string::npos);
}

TEST(StudyTable, EnsemblesHaveMeansAndSpreadsInsteadOfValues) {
  const Study study = two_cases(5);
  const StudyTable table(study);
  for (const char* name : {"runs", "perturb_amplitude", "falls", "fall_fraction", "apex_median_m_mean",
                           "apex_median_m_std", "leg_settle_s_mean", "wall_s_mean", "duration_s"})
    EXPECT_NE(table.column(name), std::string::npos) << name;
  for (const char* name : {"apex_median_m", "fell", "fall_reason", "fell_mean", "duration_s_mean"})
    EXPECT_EQ(table.column(name), std::string::npos) << name;
  EXPECT_EQ(table.header().back(), "realtime_factor_std");
}

TEST(StudyTable, ASingleRunsRowHoldsItsValuesAndVerdict) {
  const Study study = two_cases();
  const StudyTable table(study);
  const CsvRow row = table.make_row(1, {run(study)});
  ASSERT_EQ(row.size(), table.header().size());
  EXPECT_EQ(row[0], "stiff");
  EXPECT_EQ(row[1], "1");
  EXPECT_EQ(at(table, row, "controller.ks"), "3000");
  EXPECT_EQ(at(table, row, "duration_s"), "4");
  EXPECT_EQ(at(table, row, "leg_settle_s"), "0.2");
  EXPECT_EQ(at(table, row, "fall_time_s"), "");  // null
  EXPECT_EQ(at(table, row, "hops"), "");         // not in this summary
  EXPECT_EQ(at(table, row, "verdict"), "stable");
  for (const char* condition : kConditionColumns) EXPECT_EQ(at(table, row, condition), "true") << condition;

  const CsvRow fallen = table.make_row(0, {run(study, true, 2 * study.limits.pitch_mean_max_deg, false)});
  EXPECT_EQ(at(table, fallen, "verdict"), "fell");
  EXPECT_EQ(at(table, fallen, "fall_time_s"), "2.5");
  EXPECT_EQ(at(table, fallen, "pitch_ok"), "false");
  EXPECT_EQ(at(table, fallen, "hop_ok"), "false");
  EXPECT_EQ(at(table, fallen, "placement_ok"), "true");
}

TEST(StudyTable, AnEnsemblesRowReducesItsRuns) {
  const Study study = two_cases(3);
  const StudyTable table(study);
  Summary no_apex = run(study, true, 1.0);
  no_apex.set("apex_median_m", std::nan(""));  // a run that fell before its first apex
  no_apex.set("apex_clearance_m", std::nan(""));
  const CsvRow row = table.make_row(0, {run(study, false, 1.0), run(study, false, 2.5), no_apex});
  EXPECT_EQ(at(table, row, "runs"), "3");
  EXPECT_EQ(at(table, row, "falls"), "1");
  EXPECT_EQ(at(table, row, "fall_fraction"), "0.3333333333333333");
  EXPECT_EQ(at(table, row, "perturb_amplitude"), "0.02");
  EXPECT_EQ(at(table, row, "verdict"), "fell");
  EXPECT_EQ(at(table, row, "pitch_mean_deg_mean"), "1.5");
  // Sample standard deviation of 1, 2.5, 1: sqrt(((0.5)^2 + 1^2 + 0.5^2) / 2).
  EXPECT_EQ(std::stod(at(table, row, "pitch_mean_deg_std")), std::sqrt(1.5 / 2));
  // Over the two runs that have an apex: the same value twice, no spread.
  EXPECT_EQ(std::stod(at(table, row, "apex_median_m_mean")), run(study).number("apex_median_m"));
  EXPECT_EQ(at(table, row, "apex_median_m_std"), "0");
  EXPECT_EQ(at(table, row, "hops_mean"), "");    // in no run
  EXPECT_EQ(at(table, row, "hop_ok"), "false");  // the run without an apex fails it
}

TEST(StudyTable, ARowReadBackFinishesItsCaseOnlyWithTheSameSettings) {
  const Study study = two_cases(2);
  const StudyTable table(study);
  const CsvRow row = table.make_row(1, {run(study), run(study)});
  EXPECT_EQ(table.finished_case(row), std::optional<size_t>(1));

  auto changed = [&](const std::string& column, const std::string& value) {
    CsvRow other = row;
    other[table.column(column)] = value;
    return table.finished_case(other);
  };
  EXPECT_EQ(changed("case", "soft"), std::nullopt);  // another case's id at this index
  EXPECT_EQ(changed("index", "2"), std::nullopt);    // no such case
  EXPECT_EQ(changed("index", "1x"), std::nullopt);
  EXPECT_EQ(changed("index", ""), std::nullopt);
  EXPECT_EQ(changed("controller.ks", "3500"), std::nullopt);  // the study file changed the case
  EXPECT_EQ(changed("duration_s", "5"), std::nullopt);
  EXPECT_EQ(changed("runs", "3"), std::nullopt);
  EXPECT_EQ(changed("perturb_amplitude", "0.05"), std::nullopt);
  EXPECT_EQ(changed("wall_s_mean", "99"), std::optional<size_t>(1));                 // timing is not a setting
  EXPECT_EQ(table.finished_case(CsvRow(row.begin(), row.end() - 1)), std::nullopt);  // torn
}

TEST(StudyTable, CountsStableRowsByTheVerdictColumn) {
  const CsvRow header{"case", "index", "verdict"};
  EXPECT_EQ(count_stable(header, {{"a", "0", "stable"}, {"b", "1", "fell"}, {"c", "2", "stable"}}), 2u);
  EXPECT_EQ(count_stable({"case", "index"}, {{"a", "0"}}), 0u);
}

}  // namespace
}  // namespace hopsim
