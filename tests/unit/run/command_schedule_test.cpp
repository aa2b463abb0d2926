// Command schedules: what a [[command]] list means, and the one line each
// mistake gets (file, entry, key, what is allowed).
#include "hopsim/run/command_schedule.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "hopsim/core/errors.hpp"
#include "hopsim/run/run.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

std::string error_of(const std::string& text, const RobotSpec& spec) {
  try {
    parse_command_schedule(text, "cmds.toml", spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Messages that end in the schema's own wording are checked by their start.
#define EXPECT_PREFIX(text, prefix) EXPECT_EQ((text).substr(0, std::string(prefix).size()), prefix)

TEST(CommandSchedule, EntriesInTimeOrderWithSpeedOrVelocity) {
  const RobotSpec spec = test::shipped_robot("monopod3d.toml");
  const CommandSchedule s = parse_command_schedule(
      "[[command]]\nat_s = 0\nspeed = 0.5\n[[command]]\nat_s = 8\nvelocity = [0.3, -0.2]\n", "cmds.toml", spec);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].at_s, 0);
  EXPECT_EQ(s[0].command.velocity, Vec2(0.5, 0));
  EXPECT_EQ(s[1].at_s, 8);
  EXPECT_EQ(s[1].command.velocity, Vec2(0.3, -0.2));
  EXPECT_EQ(s[1].command.mode, MotionCommand::Mode::Velocity);
}

TEST(CommandSchedule, MistakesNameTheFileTheEntryAndTheKey) {
  const RobotSpec planar = test::shipped_robot("monopod2d.toml");
  EXPECT_EQ(error_of("", planar),
            "cmds.toml: command: expected [[command]] tables, each with at_s and speed, velocity or waypoints");
  EXPECT_EQ(error_of("[[command]]\nspeed = 0.5\n", planar), "cmds.toml: command[1].at_s: missing (expected [0, 1e+06] s)");
  EXPECT_EQ(error_of("[[command]]\nat_s = 1\n", planar), "cmds.toml: command[1]: give speed, velocity or waypoints besides at_s");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nspeed = 0.5\n[[command]]\nat_s = 0\nspeed = 0.2\n", planar),
            "cmds.toml: command[2].at_s: must be later than command[1].at_s (0 s), got 0");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nspeed = 1.5\n", planar),
            "cmds.toml: command[1].speed: must be within [-1.2, 1.2] m/s (controller.max_speed of " + planar.source +
                "), got 1.5");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nvelocity = [0.1, 0.1]\n", planar),
            "cmds.toml: command[1].velocity: only for 3D robots (use speed in 2D)");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nspeed = 0.1\nvelocity = [0.1, 0.1]\n", planar),
            "cmds.toml: command[1]: give either speed or velocity, not both");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = -1\nspeed = 0.1\n", planar), "cmds.toml: command[1].at_s: must be >= 0");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 0\nsped = 0.1\n", planar), "cmds.toml: sped: unknown key in command[1]");
  EXPECT_PREFIX(error_of("speed = 1\n", planar), "cmds.toml: speed: unknown key");
  EXPECT_PREFIX(error_of("[[command]\n", planar), "cmds.toml:1:") << "syntax errors name the line";
  // In tracking mode the limit is track_max_speed, and the message says so.
  const RobotSpec tracking = test::shipped_robot("monopod2d.toml", {{"controller.track", "true"}});
  EXPECT_NE(error_of("[[command]]\nat_s = 0\nspeed = 1.2\n", tracking).find("controller.track_max_speed"),
            std::string::npos);
}

TEST(CommandSchedule, HeadingsTurnRatesPathsAndTracking) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const CommandSchedule s = parse_command_schedule(
      "[[command]]\nat_s = 2\nspeed = 0.5\nheading_deg = 90\ntrack = true\n"
      "[[command]]\nat_s = 10\nspeed = 0.5\nheading_deg = 30\nturn_rate_deg_s = 10\n"
      "[[command]]\nat_s = 20\nspeed = 0.4\nwaypoints = [[1, 0], [1, 1]]\n"
      "[[command]]\nat_s = 40\nwaypoints = [[0, 0]]\n",
      "cmds.toml", spec);
  ASSERT_EQ(s.size(), 4u);
  constexpr double kDeg = std::numbers::pi / 180;
  EXPECT_DOUBLE_EQ(s[0].command.heading, 90 * kDeg);
  EXPECT_EQ(s[0].command.track, true);
  EXPECT_FALSE(s[1].command.track.has_value()) << "an entry without track takes the robot file's";
  EXPECT_NEAR(s[1].command.heading_at(10), 30 * kDeg, 1e-12) << "the heading turns from the entry's start";
  EXPECT_NEAR(s[1].command.heading_at(12), 50 * kDeg, 1e-12);
  EXPECT_EQ(s[2].command.mode, MotionCommand::Mode::Path);
  EXPECT_EQ(s[2].command.waypoints, (std::vector<Vec2>{{1, 0}, {1, 1}}));
  EXPECT_EQ(s[2].command.path_speed, 0.4);
  EXPECT_EQ(s[3].command.path_speed, spec.controller.max_speed) << "a path without speed runs the default speed";
}

TEST(CommandSchedule, SteeringMistakesNameTheKey) {
  const RobotSpec planar = test::shipped_robot("monopod2d.toml");
  const RobotSpec spatial = test::shipped_robot("monopod3d.toml");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nspeed = 0.5\nheading_deg = 10\n", planar),
            "cmds.toml: command[1].heading_deg: only for 3D robots");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nwaypoints = [[1, 1]]\n", planar),
            "cmds.toml: command[1].waypoints: only for 3D robots");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nspeed = 0.5\nturn_rate_deg_s = 31\n", spatial),
            "cmds.toml: command[1].turn_rate_deg_s: must be within [-30, 30] deg/s "
            "(controller.turn_rate_limit_deg_s of " + spatial.source + "), got 31");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nwaypoints = [[1, 1]]\nheading_deg = 10\n", spatial),
            "cmds.toml: command[1]: a path sets its own heading: no heading_deg or turn_rate_deg_s with waypoints");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nwaypoints = [[1, 1]]\nspeed = -0.2\n", spatial),
            "cmds.toml: command[1].speed: must be within [0, 1.2] m/s (controller.max_speed of " + spatial.source +
                "), got -0.2");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 0\nwaypoints = [[1, 1, 2]]\n", spatial), "cmds.toml: command[1].waypoints:");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 0\nspeed = 0.5\nheading_deg = 400\n", spatial), "cmds.toml: command[1].heading_deg: must be");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 0\nspeed = 0.5\ntrack = 1\n", spatial), "cmds.toml: command[1].track: must be true or false");
  // An entry's own track sets the limit its speed is checked against.
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nspeed = 1.1\ntrack = true\n", spatial), "");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\nspeed = 1.1\ntrack = true\n",
                     test::shipped_robot("monopod3d.toml", {{"controller.track_max_speed", "0.9"}})),
            "cmds.toml: command[1].speed: must be within [-0.9, 0.9] m/s (controller.track_max_speed of " +
                spatial.source + "), got 1.1");
}

TEST(CommandSchedule, PushesAloneOrWithACommand) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const CommandSchedule s = parse_command_schedule(
      "[[command]]\nat_s = 2\npush = { force_n = [30, -10, 0], duration_s = 0.1 }\n"
      "[[command]]\nat_s = 5\nspeed = 0.4\npush = { force_n = [0, 0, 50], duration_s = 0.2 }\n",
      "cmds.toml", spec);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_FALSE(s[0].sets_command) << "a push alone leaves the command in force";
  ASSERT_TRUE(s[0].push.has_value());
  EXPECT_EQ(s[0].push->at_s, 2);
  EXPECT_EQ(s[0].push->force, Vec3(30, -10, 0));
  EXPECT_EQ(s[0].push->duration_s, 0.1);
  EXPECT_TRUE(s[1].sets_command);
  EXPECT_EQ(s[1].command.velocity, Vec2(0.4, 0));
  EXPECT_EQ(s[1].push->force, Vec3(0, 0, 50));
  const RobotSpec planar = test::shipped_robot("monopod2d.toml");
  EXPECT_EQ(error_of("[[command]]\nat_s = 0\npush = { force_n = [1, 2, 0], duration_s = 0.1 }\n", planar),
            "cmds.toml: command[1].push.force_n: the y force must be 0 for a 2D robot (it moves in the x-z plane), got 2");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 0\npush = { force_n = [1, 0, 0] }\n", planar), "cmds.toml: command[1].push.duration_s: missing");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 0\npush = { force_n = [1, 0, 0], duration_s = 0.1, at = 1 }\n", planar), "cmds.toml: at: unknown key in command[1].push");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 0\npush = 5\n", planar), "cmds.toml: command[1].push: expected a table");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 0\npush = { force_n = [1, 0], duration_s = 0.1 }\n", planar), "cmds.toml: command[1].push.force_n:");
}

TEST(CommandSchedule, GaitSwitchesAloneOrWithACommand) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const CommandSchedule s = parse_command_schedule(
      "[[command]]\nat_s = 5\ngait = \"pace\"\n[[command]]\nat_s = 9\ngait = \"bound\"\nspeed = 1.0\n", "cmds.toml",
      spec);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].gait, "pace");
  EXPECT_FALSE(s[0].sets_command);  // the command in force goes on
  EXPECT_EQ(s[1].gait, "bound");
  EXPECT_TRUE(s[1].sets_command);
  // The speed limit is the gait in force's: the bound's 1.1 m/s in tracking mode.
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 1\ngait = \"bound\"\ntrack = true\nspeed = 1.3\n", spec),
                "cmds.toml: command[1].speed: must be within [-1.1, 1.1] m/s (controller.track_max_speed of ");
  EXPECT_PREFIX(error_of("[[command]]\nat_s = 1\ngait = \"bound\"\n[[command]]\nat_s = 2\ntrack = true\nspeed = 1.3\n",
                         spec),
                "cmds.toml: command[2].speed: must be within [-1.1, 1.1]");
  EXPECT_EQ(error_of("[[command]]\nat_s = 1\ngait = \"gallop\"\n", spec),
            "cmds.toml: command[1].gait: \"gallop\" is not a gait " + spec.source +
                " switches to during a run (allowed: trot, pace, bound, pronk)");
  const RobotSpec planar = test::shipped_robot("quadruped2d.toml");
  EXPECT_EQ(error_of("[[command]]\nat_s = 1\ngait = \"pace\"\n", planar),
            "cmds.toml: command[1].gait: \"pace\" is not a gait " + planar.source +
                " switches to during a run (allowed: trot, bound, pronk)");
  const RobotSpec monopod = test::shipped_robot("monopod3d.toml");
  EXPECT_EQ(error_of("[[command]]\nat_s = 1\ngait = \"trot\"\n", monopod),
            "cmds.toml: command[1].gait: \"trot\" is not a gait " + monopod.source +
                " switches to during a run (none: it has no gaits)");
}

TEST(CommandsStarted, AnEntryStartsAtTheStepThatReachesItsTime) {
  CommandSchedule s(2);
  s[0].at_s = 1.0;
  s[1].at_s = 8.0;
  EXPECT_EQ(commands_started(s, 0, 0.005), 0u);
  EXPECT_EQ(commands_started(s, 199, 0.005), 0u);
  EXPECT_EQ(commands_started(s, 200, 0.005), 1u);
  EXPECT_EQ(commands_started(s, 1599, 0.005), 1u);
  EXPECT_EQ(commands_started(s, 1600, 0.005), 2u);
  EXPECT_EQ(commands_started({}, 100, 0.005), 0u);
}

TEST(CommandSchedule, ARunFollowsItsEntries) {
  // The monopod in tracking mode, told 0.6 m/s from 10 s on: it runs the
  // schedule's speed over the second half, not the 0 it started with.
  const RobotSpec spec = test::shipped_robot("monopod2d.toml", {{"controller.track", "true"}});
  RunRequest request;
  request.duration_s = 30;
  request.command = test::forward(0);
  request.schedule = parse_command_schedule("[[command]]\nat_s = 10\nspeed = 0.6\n", "cmds.toml", spec);
  const Summary s = run_simulation(spec, request).summary;
  EXPECT_FALSE(s.number("fell") > 0);
  EXPECT_NEAR(s.number("speed_x_mean_mps"), 0.6, 0.03);
}

}  // namespace
}  // namespace hopsim
