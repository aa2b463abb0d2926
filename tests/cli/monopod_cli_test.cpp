// The monopod executable as a user meets it: defaults, help, outputs, exit
// codes, and nothing written when the input is bad.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

namespace hopsim {
namespace {

using MonopodCli = ProgramCli;

TEST_F(MonopodCli, RunsOnItsDefaultsFromAnyDirectory) {
  Result r = run("");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("monopod2d (2D)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did not fall"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(MonopodCli, HelpListsTheOptions) {
  Result r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--dim", "--robot", "--duration", "--speed", "--velocity", "--track", "--set", "--csv",
                             "--summary-json", "--perturb-seed", "Exit codes"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

TEST_F(MonopodCli, RejectsBadOptionsBeforeWritingAnything) {
  expect_rejected("--bogus", "--bogus");
  expect_rejected("--dim 4", "--dim");
  expect_rejected("--duration -1", "--duration");
  expect_rejected("--duration nan", "--duration");
  expect_rejected("--duration abc", "--duration");
  expect_rejected("--speed 5", "--speed 5: must be within [-1.2, 1.2]");
  expect_rejected("--velocity 0.5,0.1", "--velocity: only for 3D");
  expect_rejected("--set body.mass=-1", "body.mass: must be > 0");
  expect_rejected("--set body.mass=nan", "body.mass");
  expect_rejected("--set controller.kz=1", "--set controller.kz=1: unknown key");
  expect_rejected("--set controller.ks", "expected KEY=VALUE");
  expect_rejected("--set sim.step=0", "sim.step");
  expect_rejected("--set slider.lower_stop=0.3", "slider.lower_stop: must be <= slider.upper_stop");
  expect_rejected("--set estimator.contact_cutoff_hz=100", "Nyquist");
  expect_rejected("--robot missing.toml", "missing.toml: cannot open robot file");
  expect_rejected("--perturb-amplitude -1", "--perturb-amplitude");
  expect_rejected("--track --speed 1.5", "--speed 1.5: must be within [-1.1, 1.1] m/s (controller.track_max_speed of");
  expect_rejected("--heading 90", "--heading: only for 3D robots");
  expect_rejected("--dim 3 --heading 400", "--heading 400: must be within [-360, 360] deg");
  expect_rejected("--dim 3 --turn-rate -31",
                  "--turn-rate -31: must be within [-30, 30] deg/s (controller.turn_rate_limit_deg_s of");
  expect_rejected("--waypoint 1,1", "--waypoint: only for 3D robots");
  expect_rejected("--push 1,10,0,0", "--push 1,10,0,0: expected AT_S,FX,FY,FZ,DURATION_S");
  expect_rejected("--push 1,10,5,0,0.1", "--push 1,10,5,0,0.1: FY must be 0 for a 2D robot");
  expect_rejected("--dim 3 --waypoint 1,x", "--waypoint 1,x: expected X,Y in m (two finite numbers)");
  expect_rejected("--dim 3 --waypoint 1,1 --target 1,1", "--waypoint: not with --target");
  expect_rejected("--dim 3 --waypoint 1,1 --heading 10", "--heading: not with --waypoint");
  expect_rejected("--dim 3 --waypoint 1,1 --speed -0.5", "--speed -0.5: a path's speed must be within [0, 1.2] m/s");
  expect_rejected("--dim 3 --target 1,1 --turn-rate 10", "--turn-rate: not with --target");
  expect_rejected("--set controller.track=1", "controller.track: must be true or false, got an integer");
}

TEST_F(MonopodCli, TrackReachesTheCommandedSpeed) {
  // 30 s at 0.6 m/s, the second half's mean: the thesis's laws run 0.31
  // (README, Driving), tracking mode within 0.01 of the command.
  Result thesis = run("--speed 0.6 --duration 30");
  Result tracked = run("--speed 0.6 --duration 30 --track");
  ASSERT_EQ(thesis.exit_code, 0) << thesis.err;
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const auto speed_x = [](const std::string& out) {
    const size_t at = out.find("speed x ");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 8));
  };
  EXPECT_LT(speed_x(thesis.out), 0.4) << thesis.out;
  EXPECT_NEAR(speed_x(tracked.out), 0.6, 0.01) << tracked.out;
  ASSERT_EQ(run("--speed 0.6 --duration 5 --track --csv flag.csv").exit_code, 0);
  ASSERT_EQ(run("--speed 0.6 --duration 5 --set controller.track=true --csv key.csv").exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "flag.csv"), slurp(dir_ / "key.csv")) << "--track is controller.track";
}

TEST_F(MonopodCli, BrokenRobotFileNamesFileAndLine) {
  std::ofstream(dir_ / "broken.toml") << "[robot]\nname = \"x\"\nkind = \"monopod\n";
  expect_rejected("--robot broken.toml", "broken.toml:3");
  std::ofstream(dir_ / "broken.toml") << "";
  expect_rejected("--robot broken.toml", "robot.kind: missing");
}

TEST_F(MonopodCli, UnwritableOutputsFailWithExitOne) {
  Result r = run("--duration 1 --csv /nonexistent-dir/out.csv");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-dir/out.csv: cannot create"), std::string::npos) << r.err;
  r = run("--duration 1 --csv /dev/full");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("/dev/full: write failed"), std::string::npos) << r.err;
  r = run("--duration 1 --summary-json /dev/full");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  r = run("--duration 1 --csv .");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{}) << "nothing half-written";
}

TEST_F(MonopodCli, WritesThroughDevicesAndLinksWithoutReplacingThem) {
  // Renaming a temporary onto /dev/stdout would replace the device link itself.
  Result r = run("--duration 1 --summary-json /dev/stdout --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"robot\": \"monopod2d\""), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
  fs::create_symlink(dir_ / "target.json", dir_ / "link.json");
  ASSERT_EQ(run("--duration 1 --summary-json link.json").exit_code, 0);
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_NE(slurp(dir_ / "target.json").find("\"robot\""), std::string::npos);
}

TEST_F(MonopodCli, SameCommandSameTelemetryBitForBit) {
  ASSERT_EQ(run("--dim 3 --duration 4 --perturb-seed 5 --csv a.csv").exit_code, 0);
  ASSERT_EQ(run("--dim 3 --duration 4 --perturb-seed 5 --csv b.csv").exit_code, 0);
  const std::string a = slurp(dir_ / "a.csv");
  EXPECT_EQ(a, slurp(dir_ / "b.csv"));
  // 800 rows of every body's pose among the thesis's state variables.
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 801);
  const std::string header = a.substr(0, a.find('\n'));
  for (const char* column : {"t,", "body_vx", "pitch", "leg1_angle_y", "leg1_torque_x", "slider1_force",
                             "foot1_contact_raw", "foot1_ground_time", "v_des_x", "p_des_x", "body_qw",
                             "slider1_qz"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
}

TEST_F(MonopodCli, SummaryJsonHasEveryKey) {
  ASSERT_EQ(run("--duration 4 --summary-json s.json").exit_code, 0);
  const std::string json = slurp(dir_ / "s.json");
  for (const char* key :
       {"robot", "dim", "gait", "duration_s", "step_s", "steps", "fell", "fall_time_s", "fall_reason", "hops",
        "apex_median_m", "apex_min_m", "apex_max_m", "pitch_mean_deg", "pitch_rms_deg", "pitch_max_abs_deg",
        "roll_mean_deg", "roll_rms_deg", "roll_max_abs_deg", "speed_x_mean_mps", "speed_y_mean_mps", "drift_y_m",
        "yaw_end_deg", "hop_period_median_s", "stance_time_median_s", "wall_s", "steps_per_s", "realtime_factor"})
  {
    std::string quoted = std::string(1, '"').append(key).append("\":");  // (GCC 12 -Wrestrict false positive with +)
    EXPECT_NE(json.find(quoted), std::string::npos) << key;
  }
  EXPECT_NE(json.find("\"gait\": null"), std::string::npos);
  EXPECT_NE(json.find("\"fell\": false"), std::string::npos);
  EXPECT_NE(json.find("\"steps\": 800"), std::string::npos);
}

TEST_F(MonopodCli, InterruptKeepsWholeRowsAndExits130) {
  const std::string csv = (dir_ / "long.csv").string();
  EXPECT_EQ(interrupt_after("monopod", {"--duration", "100000", "--csv", csv, "--quiet"},
                            std::chrono::milliseconds(300), SIGINT, [&] {
                              // Running: its log (under a temporary name until it closes) has rows.
                              for (const auto& entry : fs::directory_iterator(dir_))
                                if (entry.path().filename().string().rfind("long.csv", 0) == 0 &&
                                    entry.is_regular_file() && entry.file_size() > 0)
                                  return true;
                              return false;
                            }),
            130);
  const std::string text = slurp(csv);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto header_commas = std::count(text.begin(), text.begin() + text.find('\n'), ',');
  std::istringstream lines(text);
  std::string line;
  long rows = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), header_commas);
    ++rows;
  }
  EXPECT_GT(rows, 10);
  EXPECT_EQ(files(), std::vector<std::string>{"long.csv"}) << "no temporary left behind";
}

}  // namespace
}  // namespace hopsim
