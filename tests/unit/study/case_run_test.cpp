#include "hopsim/study/case_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hopsim/run/run.hpp"
#include "hopsim/study/study_measures.hpp"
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

TEST(StudyCaseRun, WithoutCommandKeysARunIsTheRunOfBeforeThem) {
  // What run_study_case did before studies had command keys, written out.
  const Study study = two_stiffnesses();
  const RobotSpec& spec = study.specs[0];
  RunRequest request;
  request.command.velocity = {spec.controller.max_speed, 0};
  request.initial = perturbed_start(spec.dim, 1, study.perturb_amplitude);
  request.duration_s = study.duration_s;
  StudyMeasures measures(spec, study.duration_s / 2);
  RunOutcome before = run_simulation(spec, request, &measures);
  measures.add_to(before.summary);
  const Summary now = run_study_case(study, 0, 1);
  EXPECT_EQ(without_timing(now), without_timing(before.summary));
  EXPECT_EQ(now.find(kAchievedSpeedKey), nullptr);
}

TEST(StudyCaseRun, ACommandedSpeedIsRunAndItsAchievedSpeedAdded) {
  const Study study = parse_study(
      "[study]\nprogram = \"monopod\"\nduration_s = 4.0\n"
      "[grid]\ncontroller.track = [true]\ncommand.speed = [0.0, 0.5]\n",
      "inline.toml");
  const Summary at_rest = run_study_case(study, 0, 0);
  const Summary running = run_study_case(study, 1, 0);
  EXPECT_EQ(running.number(kAchievedSpeedKey), running.number("speed_x_mean_mps"));
  EXPECT_LT(std::abs(at_rest.number(kAchievedSpeedKey)), 0.05);
  EXPECT_GT(running.number(kAchievedSpeedKey), 0.3);  // told 0.5: tracking mode gets near it within 4 s
}

TEST(StudyCaseRun, AchievedSpeedIsAlongTheCommandedDirection) {
  Summary s;
  s.set("speed_x_mean_mps", 0.3);
  s.set("speed_y_mean_mps", 0.4);
  EXPECT_EQ(achieved_speed(s, CaseCommand{0.5, 0}, 2), 0.3);
  EXPECT_EQ(achieved_speed(s, CaseCommand{0.5, 90}, 2), 0.3);  // 2D has no heading
  EXPECT_NEAR(achieved_speed(s, CaseCommand{0.5, 90}, 3), 0.4, 1e-12);
  EXPECT_NEAR(achieved_speed(s, CaseCommand{0.5, 180}, 3), -0.3, 1e-12);
  EXPECT_NEAR(achieved_speed(s, CaseCommand{0.5, -45}, 3), (0.3 - 0.4) / std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace hopsim
