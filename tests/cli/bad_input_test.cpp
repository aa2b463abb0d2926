// The bad-input battery over every robot program, the rendering options and
// the telemetry logs --replay reads: each gets one line naming what is wrong,
// exit 2 (bad input) or 1 (the environment), and leaves no output behind.
// hopsweep's study files have their own battery in tests/study.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include "hopsim/run/robot_registry.hpp"

namespace hopsim {
namespace {

using BadInput = ProgramCli;

TEST_F(BadInput, EveryRobotProgramRejectsBadOptions) {
  for (const RobotEntry& robot : robot_registry()) {
    const std::string& program = robot.kind.name;
    expect_rejected("--nonsense", "--nonsense", program);
    expect_rejected("--duration 0", "--duration", program);
    expect_rejected("--duration inf", "--duration", program);
    expect_rejected("--duration -5", "--duration", program);
    expect_rejected("--speed nan", "--speed", program);
    expect_rejected("--speed 99", "--speed 99: must be within", program);
    expect_rejected("--target 1", "--target", program);
    expect_rejected("--perturb-seed -1", "--perturb-seed", program);
    expect_rejected("--perturb-amplitude nan", "--perturb-amplitude", program);
    expect_rejected("--set body.mass=0", "body.mass: must be > 0", program);
    expect_rejected("--set leg.mass=-3", "leg.mass: must be > 0", program);
    expect_rejected("--set slider.mass=inf", "slider.mass", program);
    expect_rejected("--set 'controller.k3=\"x\"'", "controller.k3: must be a number", program);
    expect_rejected("--set sim.step=-0.004", "sim.step", program);
    expect_rejected("--set leg.angle_limit_deg=95", "leg.angle_limit_deg", program);
    expect_rejected("--set estimator.velocity_cutoff_hz=1000", "Nyquist", program);
    expect_rejected("--set slider.lower_stop=1", "slider.lower_stop", program);
    expect_rejected("--set nosuch.key=1", "unknown key", program);
    expect_rejected("--robot /nonexistent.toml", "/nonexistent.toml: cannot open robot file", program);
    expect_rejected("--robot /", "/: is a directory", program);
    expect_rejected("--set controller.track=1", "controller.track: must be true or false", program);
    expect_rejected("--commands /nonexistent.toml", "/nonexistent.toml: cannot open command file", program);
    std::ofstream(dir_ / "cmds.toml") << "[[command]]\nat_s = 2\nspeed = 99\n";
    expect_rejected("--commands cmds.toml", "cmds.toml: command[1].speed: must be within", program);
    std::ofstream(dir_ / "cmds.toml") << "[[command]]\nat_s = 2\n";
    expect_rejected("--commands cmds.toml", "cmds.toml: command[1]: give speed, velocity or waypoints", program);
    fs::remove(dir_ / "cmds.toml");
    expect_rejected("--terrain /nonexistent.toml", "/nonexistent.toml: cannot open terrain file", program);
    std::ofstream(dir_ / "ground.toml") << "[[step]]\nx_m = 3\nheight_m = 9\n";
    expect_rejected("--terrain ground.toml", "ground.toml: step[1].height_m: must be [-2, 2] m, got 9",
                    program);
    std::ofstream(dir_ / "ground.toml") << "[[gap]]\nfrom_x_m = -0.5\nto_x_m = 0.5\n";
    expect_rejected("--terrain ground.toml", "ground.toml: a gap lies under the robot's start", program);
    fs::remove(dir_ / "ground.toml");
  }
  // Terrain-aware placement: only on a terrain, and only the robots that plan.
  expect_rejected("--plan-footholds", "--plan-footholds: give --terrain", "monopod");
  expect_rejected("--plan-footholds --terrain " + test::robot_path("terrain/gaps_30cm.toml"),
                  "--plan-footholds: only the planar robots with one flight at a time", "quadruped");
  expect_rejected("--dim 3 --plan-footholds --terrain " + test::robot_path("terrain/gaps_30cm.toml"),
                  "--plan-footholds: only the planar robots", "monopod");
  // Blind ground adaptation: the biped's and the quadruped's (the hoppers meet the targets as they are).
  expect_rejected("--adapt-to-ground", "--adapt-to-ground", "monopod");
  expect_rejected("--set controller.liftoff_speed_gain=-1", "controller.liftoff_speed_gain", "quadruped");
  expect_rejected("--gait gallop", "--gait", "quadruped");
  expect_rejected("--dim 2 --gait pace", "same as --gait trot", "quadruped");
  expect_rejected("--dim 3", "--dim", "biped");
  // A robot file's gait sections are checked whichever gait runs.
  std::ofstream(dir_ / "gaits.toml") << slurp(test::robot_path("quadruped3d.toml"))
                                     << "\n[gait.bound.leg]\nmass = -1.0\n";
  expect_rejected("--robot gaits.toml --gait trot", "gaits.toml: gait.bound: leg.mass: must be > 0, got -1",
                  "quadruped");
  fs::remove(dir_ / "gaits.toml");
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_F(BadInput, RenderingOptionsAreCheckedBeforeTheRun) {
  expect_rejected("--frames f --fps 0", "--fps");
  expect_rejected("--frames f --fps -30", "--fps");
  expect_rejected("--frames f --fps nan", "--fps");
  expect_rejected("--frames f --size 0x0", "--size 0x0");
  expect_rejected("--frames f --size abc", "--size abc");
  expect_rejected("--frames f --size 640x", "--size 640x");
  expect_rejected("--frames f --size 100000x100000", "OSMesa cannot allocate");
  expect_rejected("--video out.avi", "--video");
  expect_rejected("--camera 1,2,3", "--camera");
  expect_rejected("--replay log.csv", "--replay");  // no --frames or --video to render into
  EXPECT_EQ(files(), std::vector<std::string>{}) << "no frames directory made for bad input";
  std::ofstream(dir_ / "busy_file") << "x";
  fs::create_directories(dir_ / "busy");
  std::ofstream(dir_ / "busy" / "keep.txt") << "mine";
  expect_rejected("--frames busy", "not empty");
  Result r = run("--duration 1 --frames busy_file/sub");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the environment: a file stands where the directory should go
  EXPECT_NE(r.err.find("busy_file/sub"), std::string::npos) << r.err;
}

TEST_F(BadInput, MalformedTelemetryLogsAreRejectedByLineAndColumn) {
  ASSERT_EQ(run("--duration 0.05 --csv good.csv").exit_code, 0);
  std::ifstream in(dir_ / "good.csv");
  std::string header, row1, row2;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  auto write = [&](const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; };
  write("empty.csv", "");
  write("header_only.csv", header + "\n");
  write("wrong_columns.csv", "t,x\n0,1\n");
  write("word.csv", header + "\n" + row1.substr(0, row1.find(',')) + ",abc" + row1.substr(row1.find(',', row1.find(',') + 1)) + "\n");
  write("nan.csv", header + "\n" + "nan" + row1.substr(row1.find(',')) + "\n");
  write("short_row.csv", header + "\n" + row1.substr(0, row1.size() / 2) + "\n");
  write("long_row.csv", header + "\n" + row1 + ",7\n");
  write("time_backwards.csv", header + "\n" + row2 + "\n" + row1 + "\n");
  const std::pair<const char*, const char*> cases[] = {
      {"empty.csv", "empty telemetry log"},
      {"header_only.csv", "header but no rows"},
      {"wrong_columns.csv", "wrong_columns.csv:1: column 'body_x' missing"},
      {"word.csv", "word.csv:2: column 2"},
      {"nan.csv", "nan.csv:2: column 1 (t)"},
      {"short_row.csv", "short_row.csv:2"},
      {"long_row.csv", "long_row.csv:2"},
      {"time_backwards.csv", "time_backwards.csv:3: time t must increase"},
      {"missing.csv", "missing.csv: cannot open"},
      {".", "is a directory"},
  };
  for (const auto& [log, names] : cases) {
    Result bad = run(std::string("--replay ") + log + " --frames frames");
    EXPECT_EQ(bad.exit_code, 2) << log << ": " << bad.err;
    EXPECT_NE(bad.err.find(names), std::string::npos) << log << ": " << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
    EXPECT_FALSE(fs::exists(dir_ / "frames")) << log << ": nothing is created for a bad log";
    fs::remove_all(dir_ / "frames");
  }
}

TEST_F(BadInput, AFallenRunIsARunNotAnError) {
  // A fall is a result: exit 0 with the fall and its reason in the summary.
  Result r = run("--duration 30 --set controller.k3=0 --set controller.k4=0 --perturb-seed 1 --summary-json s.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("FELL at"), std::string::npos) << r.out;
  std::ifstream in(dir_ / "s.json");
  std::stringstream json;
  json << in.rdbuf();
  EXPECT_NE(json.str().find("\"fell\": true"), std::string::npos);
}

}  // namespace
}  // namespace hopsim
