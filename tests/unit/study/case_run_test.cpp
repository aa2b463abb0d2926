#include "hopsim/study/case_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hopsim/study/study_table.hpp"

namespace hopsim {
namespace {

Study two_stiffnesses() {
  return parse_study(
      "[study]\nprogram = \"monopod\"\nduration_s = 2.0\nperturb_amplitude = 0.05\n"
      "[[case]]\nid = \"soft\"\ncontroller.ks = 2000.0\n"
      "[[case]]\nid = \"stiff\"\ncontroller.ks = 3000.0\n",
      "inline.toml");
}

// The summary's fields as text, timing left out: what must repeat exactly.
std::vector<std::string> without_timing(const Summary& summary) {
  std::vector<std::string> out;
  for (const auto& [key, value] : summary.fields)
    if (!is_timing_column(key)) out.push_back(key + "=" + format_value(value));
  return out;
}

TEST(StudyCaseRun, RunsTheCaseForTheStudysDurationWithItsMeasures) {
  const Study study = two_stiffnesses();
  const Summary summary = run_study_case(study, 0, 0);
  EXPECT_EQ(summary.number("duration_s"), 2.0);
  EXPECT_EQ(summary.number("fell"), 0);
  EXPECT_EQ(summary.number("steps"), std::round(2.0 / study.specs[0].sim.step));
  for (const char* key : {"apex_clearance_m", "placement_error_m", "leg_settle_s"}) {
    ASSERT_NE(summary.find(key), nullptr) << key;
    EXPECT_TRUE(std::isfinite(summary.number(key))) << key;
  }
}

TEST(StudyCaseRun, RepeatsExactlyAndEachSeedIsItsOwnStart) {
  const Study study = two_stiffnesses();
  const auto unperturbed = without_timing(run_study_case(study, 0, 0));
  EXPECT_EQ(without_timing(run_study_case(study, 0, 0)), unperturbed);
  const auto seed1 = without_timing(run_study_case(study, 0, 1));
  EXPECT_EQ(without_timing(run_study_case(study, 0, 1)), seed1);
  EXPECT_NE(seed1, unperturbed);
  EXPECT_NE(without_timing(run_study_case(study, 0, 2)), seed1);
}

TEST(StudyCaseRun, EachCaseRunsWithItsOwnOverrides) {
  const Study study = two_stiffnesses();
  EXPECT_NE(run_study_case(study, 0, 0).number("apex_median_m"), run_study_case(study, 1, 0).number("apex_median_m"));
  EXPECT_THROW(run_study_case(study, 2, 0), std::out_of_range);
}

}  // namespace
}  // namespace hopsim
