// Study files' command keys (command.speed, command.heading_deg): read from
// cases, axes and [base] beside robot-file keys, validated against each
// case's speed limit in force, and absent, every case runs as before.
#include "hopsim/study/study.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hopsim/core/errors.hpp"

namespace hopsim {
namespace {

constexpr const char* kMonopod2d = "[study]\nprogram = \"monopod\"\nduration_s = 2.0\n";
constexpr const char* kMonopod3d = "[study]\nprogram = \"monopod\"\ndim = 3\nduration_s = 2.0\n";

std::string error_of(const std::string& text) {
  try {
    parse_study(text, "inline.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(StudyCommandKeys, WithoutThemEveryCaseRunsTheFilesTopSpeedStraightAhead) {
  const Study s = parse_study(std::string(kMonopod2d) + "[grid]\ncontroller.ks = [2000.0, 2500.0]\n", "inline.toml");
  EXPECT_FALSE(s.sets_command);
  EXPECT_FALSE(s.varies_speed());
  EXPECT_TRUE(s.skipped_cases.empty());
  EXPECT_EQ(s.parameter_keys, std::vector<std::string>{"controller.ks"});
  for (const auto& c : s.cases) {
    EXPECT_EQ(c.command.speed_mps, s.specs.front().controller.max_speed);  // 1.2 m/s, what every study ran before
    EXPECT_EQ(c.command.heading_deg, 0);
  }
}

TEST(StudyCommandKeys, AModeBySpeedGridVariesTheSpeedFastestAndLeavesOutWhatAModeCannotRun) {
  // monopod2d.toml: controller.max_speed 1.2, controller.track_max_speed 1.0.
  const Study s = parse_study(std::string(kMonopod2d) +
                                  "[grid]\ncommand.speed = [0.0, 0.6, 1.2]\ncontroller.track = [false, true]\n",
                              "inline.toml");
  EXPECT_TRUE(s.sets_command);
  EXPECT_TRUE(s.varies_speed());
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].key, "controller.track");  // robot keys first: the mode varies slowest
  EXPECT_EQ(s.parameter_keys, (std::vector<std::string>{"controller.track", "command.speed"}));
  std::vector<std::string> ids;
  for (const auto& c : s.cases) ids.push_back(c.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"controller.track=false;command.speed=0",
                                           "controller.track=false;command.speed=0.6",
                                           "controller.track=false;command.speed=1.2",
                                           "controller.track=true;command.speed=0",
                                           "controller.track=true;command.speed=0.6"}));
  ASSERT_EQ(s.specs.size(), s.cases.size());
  EXPECT_TRUE(s.specs[3].controller.track);
  EXPECT_EQ(s.cases[1].command.speed_mps, 0.6);
  EXPECT_EQ(s.cases[4].parameter_values, (std::vector<std::string>{"true", "0.6"}));
  ASSERT_EQ(s.skipped_cases.size(), 1u);
  EXPECT_TRUE(contains(s.skipped_cases[0], "controller.track=true;command.speed=1.2: command.speed must be within "
                                           "[-1.1, 1.1] m/s (controller.track_max_speed of"))
      << s.skipped_cases[0];
}

TEST(StudyCommandKeys, CasesSetSpeedAndHeadingAndTheOthersShowTheirDefaults) {
  const Study s = parse_study(std::string(kMonopod3d) +
                                  "[[case]]\nid = \"plain\"\n"
                                  "[[case]]\nid = \"tracking\"\ncontroller.track = true\n"
                                  "[[case]]\nid = \"north\"\ncommand.speed = 0.5\ncommand.heading_deg = 90\n",
                              "inline.toml");
  EXPECT_TRUE(s.sets_command);
  EXPECT_EQ(s.parameter_keys,
            (std::vector<std::string>{"controller.track", "command.speed", "command.heading_deg"}));
  // Unset: the executables' default speed, min(max_speed 1.2, the limit in force), and heading 0.
  EXPECT_EQ(s.cases[0].parameter_values, (std::vector<std::string>{"false", "1.2", "0"}));
  EXPECT_EQ(s.cases[1].parameter_values, (std::vector<std::string>{"true", "1.2", "0"}));  // track_max_speed 1.2
  EXPECT_EQ(s.cases[1].command.speed_mps, 1.2);
  EXPECT_EQ(s.cases[2].parameter_values, (std::vector<std::string>{"false", "0.5", "90"}));
  EXPECT_EQ(s.cases[2].command.speed_mps, 0.5);
  EXPECT_EQ(s.cases[2].command.heading_deg, 90);
}

TEST(StudyCommandKeys, BaseSetsTheCommandOfEveryCaseAndACaseWins) {
  const Study s = parse_study(std::string(kMonopod2d) +
                                  "[base]\ncommand.speed = 0.4\n"
                                  "[[case]]\nid = \"a\"\ncontroller.ks = 2500.0\n"
                                  "[[case]]\nid = \"b\"\ncommand.speed = -0.6\n",
                              "inline.toml");
  EXPECT_TRUE(s.sets_command);
  EXPECT_EQ(s.cases[0].command.speed_mps, 0.4);
  EXPECT_EQ(s.cases[1].command.speed_mps, -0.6);  // backwards is within the limit too
}

TEST(StudyCommandKeys, ASpeedBeyondTheLimitInForceIsAnErrorInACase) {
  EXPECT_EQ(error_of(std::string(kMonopod2d) + "[[case]]\nid = \"fast\"\ncommand.speed = 1.5\n"),
            "inline.toml: case fast: command.speed: must be within [-1.2, 1.2] m/s (controller.max_speed of " +
                std::string(HOPSIM_SOURCE_DIR) + "/robots/monopod2d.toml), got 1.5");
  const std::string tracking =
      error_of(std::string(kMonopod2d) + "[[case]]\nid = \"t\"\ncontroller.track = true\ncommand.speed = 1.15\n");
  EXPECT_TRUE(contains(tracking, "inline.toml: case t: command.speed: must be within [-1.1, 1.1] m/s "
                                 "(controller.track_max_speed of"))
      << tracking;
}

TEST(StudyCommandKeys, ASpeedNoGridCaseCanRunIsAnError) {
  const std::string e =
      error_of(std::string(kMonopod2d) + "[grid]\ncontroller.track = [false, true]\ncommand.speed = [0.3, 5.0]\n");
  EXPECT_TRUE(contains(e, "inline.toml: grid.command.speed: no case can run 5 m/s: grid case "
                          "controller.track=false;command.speed=5: must be within [-1.2, 1.2] m/s"))
      << e;
  const std::string from_base =
      error_of(std::string(kMonopod2d) + "[base]\ncommand.speed = 3.0\n[grid]\ncontroller.ks = [2000.0]\n");
  EXPECT_TRUE(contains(from_base, "inline.toml: base.command.speed: no case can run 3 m/s")) << from_base;
}

TEST(StudyCommandKeys, HeadingIsFor3dWithinAFullTurn) {
  const std::string planar =
      error_of(std::string(kMonopod2d) + "[[case]]\nid = \"a\"\ncommand.heading_deg = 45\n");
  EXPECT_EQ(planar, "inline.toml: case a: command.heading_deg: only for 3D robots (this study has dim = 2)");
  const std::string beyond = error_of(std::string(kMonopod3d) + "[grid]\ncommand.heading_deg = [0, 400]\n");
  EXPECT_EQ(beyond,
            "inline.toml: grid case command.heading_deg=400: command.heading_deg: must be within [-360, 360] deg, "
            "got 400");
}

TEST(StudyCommandKeys, UnknownKeysAndValuesThatAreNotNumbersAreErrors) {
  const std::string unknown = error_of(std::string(kMonopod2d) + "[[case]]\nid = \"a\"\ncommand.sped = 0.5\n");
  EXPECT_TRUE(contains(unknown, "inline.toml: case a: command.sped: unknown key (allowed: command.speed, "
                                "command.heading_deg, command.push_impulse_ns, command.push_direction_deg, command.terrain_scale)"))
      << unknown;
  const std::string text = error_of(std::string(kMonopod2d) + "[grid]\ncommand.speed = [\"fast\"]\n");
  EXPECT_TRUE(contains(text, "command.speed: must be a number in m/s, got \"fast\"")) << text;
  const std::string flag = error_of(std::string(kMonopod2d) + "[[case]]\nid = \"a\"\ncommand.speed = true\n");
  EXPECT_TRUE(contains(flag, "case a: command.speed: must be a number in m/s, got true")) << flag;
}

}  // namespace
}  // namespace hopsim
