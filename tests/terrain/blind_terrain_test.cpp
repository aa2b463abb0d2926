// Blind robustness (issue 14 item 4): every robot and gait in tracking mode
// at its running speed, 20 perturbed runs each, over 20 m of a 5 cm step up
// and down, slopes of +5 and -5 degrees and 2 cm rough ground, none of which
// it knows. The same runs as the shipped studies robots/studies/terrain_*
// at scale 1 (and -1), so the figures match the README's table.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "ensemble.hpp"
#include "hopsim/run/run.hpp"
#include "hopsim/terrain/terrain_file.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

constexpr int kRuns = 20;

struct Robot {
  const char* file;
  const char* gait;
  double speed;  // m/s, its running speed (the push and speed studies')
  bool adapt_to_ground = false;  // --adapt-to-ground (still blind: it knows only its own footholds)
  std::vector<Override> overrides = {};  // robot-file keys set apart from the shipped file
};

struct Figures {
  int falls = 0;
  int stalls = 0;  // did not fall, but its second half's mean speed fell below half the command
};

// 23 m at the running speed, plus 3 s: 20 m past the terrain's start at 3 m.
double duration_for(const Robot& robot) { return 23.0 / robot.speed + 3; }

Figures run_blind(const Robot& robot, const std::string& terrain_file, double scale, int runs = kRuns) {
  std::vector<Override> overrides = {{"controller.track", "true"}};
  if (robot.adapt_to_ground) overrides.push_back({"controller.adapt_to_ground", "true"});  // a quadruped key
  overrides.insert(overrides.end(), robot.overrides.begin(), robot.overrides.end());
  const RobotSpec spec = test::shipped_robot(robot.file, overrides, robot.gait);
  const auto terrain = std::make_shared<const Terrain>(
      load_terrain(std::string(HOPSIM_SOURCE_DIR) + "/robots/terrain/" + terrain_file).scaled(scale), spec.dim);
  RunRequest request;
  request.command.velocity = {robot.speed, 0};
  request.gait = robot.gait;
  request.duration_s = duration_for(robot);
  request.terrain = terrain;
  const test::Ensemble ensemble = test::run_ensemble(spec, request, runs);
  Figures figures;
  figures.falls = ensemble.falls;
  for (const Summary& s : ensemble.summaries)
    if (!(s.number("fell") > 0) && s.number("speed_x_mean_mps") < 0.5 * robot.speed) ++figures.stalls;
  std::printf("%s %s%s on %s x %g: falls %d/%d, stalls %d\n", robot.file, robot.gait,
              robot.adapt_to_ground ? " adapting" : "", terrain_file.c_str(), scale, figures.falls, runs, figures.stalls);
  return figures;
}

struct Measured {
  int step_up, step_down, slope_up, slope_down, rough;
};

// Bands: falls (and stalls) at most as measured. The target is 0
// everywhere; where more fell the README's table says so.
void expect_blind(const Robot& robot, const Measured& falls, const Measured& stalls = {}) {
  const auto check = [&](const char* file, double scale, int measured_falls, int measured_stalls) {
    const Figures f = run_blind(robot, file, scale);
    EXPECT_LE(f.falls, measured_falls) << file << " x " << scale;
    EXPECT_LE(f.stalls, measured_stalls) << file << " x " << scale;
  };
  check("step_up_5cm.toml", 1, falls.step_up, stalls.step_up);
  check("step_up_5cm.toml", -1, falls.step_down, stalls.step_down);
  check("slope_up_5deg.toml", 1, falls.slope_up, stalls.slope_up);
  check("slope_up_5deg.toml", -1, falls.slope_down, stalls.slope_down);
  check("rough_2cm.toml", 1, falls.rough, stalls.rough);
}

// The hoppers meet the target: no fall on any of the five.
TEST(BlindTerrain, Monopod2D) { expect_blind({"monopod2d.toml", "", 0.5}, {0, 0, 0, 0, 0}); }
TEST(BlindTerrain, Monopod3D) { expect_blind({"monopod3d.toml", "", 0.5}, {0, 0, 0, 0, 0}); }
// The biped: 2 of 20 fall on the rough ground (pitched over).
TEST(BlindTerrain, Biped) { expect_blind({"biped.toml", "", 1.0}, {0, 0, 0, 0, 2}); }
// With --adapt-to-ground its liftoff speed servo keeps the hop on rough ground
// (120 runs: 1 fall against 7; README, Terrain), and nothing else falls.
TEST(BlindTerrain, BipedAdaptingToTheGround) { expect_blind({"biped.toml", "", 1.0, true}, {0, 0, 0, 0, 0}); }
// The quadruped's gaits fall short: the 3D trot and pace climb the slope
// badly (16 and 20 of 20), the pace trips on the step up (10; 15 before its
// lone foot yielded, controller.track_lone_foot_force), the 3D bound
// falls on rough ground (10; 14 before its roll rate term was limited, 20
// before its integral along the heading was bounded, robots/quadruped3d.toml),
// the 2D trot stops on the climb (16 stalls and 4 falls; 20 stalls before
// its tracking gains: thrown back at the slope's foot, it ends standing
// still with a retracted resting foot on the rising ground).
TEST(BlindTerrain, Quadruped3DTrot) {
  expect_blind({"quadruped3d.toml", "trot", 1.0}, {2, 1, 16, 9, 2}, {0, 0, 3, 0, 0});
}
// A setting against another on one terrain: `runs` runs each, the first
// falling at most `at_most` times, the second at least `at_least`.
void expect_fewer_falls(const Robot& robot, const std::vector<Override>& setting,
                        const std::vector<Override>& against, const std::string& terrain_file, int runs, int at_most,
                        int at_least) {
  Robot with = robot, without = robot;
  with.overrides = setting;
  without.overrides = against;
  EXPECT_LE(run_blind(with, terrain_file, 1, runs).falls, at_most);
  EXPECT_GE(run_blind(without, terrain_file, 1, runs).falls, at_least);
}
// The biped's late reach (controller.flight_extension_fall_speed, an
// option): its flying leg stays up until the body falls at 0.3 m/s. Reaching
// from the apex on, the foot hangs about 9 cm above the ground it left, so a
// 10 cm step met it at the apex: the body landed not falling and vaulted
// over the stiff leg to its hip stop. On the five it falls nowhere (40 runs
// each: 0, 0, 0, 0, 0); the rough ground's 2 falls go (README, Terrain).
const std::vector<Override> kLateReach = {{"controller.flight_extension_fall_speed", "0.3"}};
TEST(BlindTerrain, BipedWithALateReach) {
  expect_blind({"biped.toml", "", 1.0, false, kLateReach}, {0, 0, 0, 0, 0});
}
// The 10 cm step (the 5 cm one twice), 40 runs: 0 falls with the late reach,
// 9 without. Bands: 2 above 0; 4, about two standard deviations below 9.
TEST(BlindTerrain, TheBipedsLateReachTakesATenCentimetreStep) {
  Robot late = {"biped.toml", "", 1.0, false, kLateReach}, shipped = {"biped.toml", "", 1.0};
  EXPECT_LE(run_blind(late, "step_up_5cm.toml", 2, 40).falls, 2);
  EXPECT_GE(run_blind(shipped, "step_up_5cm.toml", 2, 40).falls, 4);
}
// Up the stairs of 10 cm risers, blind, 60 runs: with the late reach and the
// sliders retracting 5 cm further (slider.lower_stop -0.05, 5 cm more than
// the thesis's stroke) 11 fell; the late reach alone 32, the retraction alone
// 24, as shipped 53. A swinging foot no longer trips on the riser ahead as
// often, and a foot that meets the next tread while reaching stands where it
// landed. Bands: about two standard deviations either side.
TEST(BlindTerrain, TheBipedClimbsTheStairsWithALateReachAndALongerRetraction) {
  std::vector<Override> both = kLateReach;
  both.push_back({"slider.lower_stop", "-0.05"});
  const auto falls = [](const std::vector<Override>& overrides) {
    return run_blind({"biped.toml", "", 1.0, false, overrides}, "stairs_10cm.toml", 1, 60).falls;
  };
  EXPECT_LE(falls(both), 17);
  EXPECT_GE(falls(kLateReach), 22);
  EXPECT_GE(falls({{"slider.lower_stop", "-0.05"}}), 18);
  EXPECT_GE(falls({}), 45);
}
// The same with the resting leg retracted 5 cm further still
// (slider.resting_retraction 0.05, an option): standing 4-7 cm before a
// riser, the resting foot, about 10 cm above the stance's ground, struck the
// tread above as it swung by. At 0.9 m/s, where two steps span a tread
// (README, Terrain), 100 runs: 4 fell with it, 14 without (1.0 m/s, 400
// runs: 46 and 73). Bands: about two standard deviations either side.
TEST(BlindTerrain, TheBipedsRestingFootClearsTheTreadAboveWhenRetractedFurther) {
  std::vector<Override> both = kLateReach;
  both.push_back({"slider.lower_stop", "-0.05"});
  std::vector<Override> all_three = both;
  all_three.push_back({"slider.resting_retraction", "0.05"});
  expect_fewer_falls({"biped.toml", "", 0.9}, all_three, both, "stairs_10cm.toml", 100, 8, 7);
}
TEST(BlindTerrain, Quadruped3DPace) { expect_blind({"quadruped3d.toml", "pace", 1.0}, {10, 1, 20, 0, 10}); }
// A side pair of the pace that lands one foot first on the step vaults over
// that foot, whose slider the thesis's thrust holds at its upper stop, and
// rolls over within 2 s. In tracking mode that foot yields until its
// partner is down (controller.track_lone_foot_force 0 in the pace's
// section). Measured on the 5 cm step up, 60 runs: 23 falls so, 42 with
// the thrust (inf). Bands: the measured counts give or take a few runs.
TEST(BlindTerrain, ThePaceTripsLessOnAStepWhenItsLoneFootYields) {
  expect_fewer_falls({"quadruped3d.toml", "pace", 1.0}, {}, {{"controller.track_lone_foot_force", "inf"}},
                     "step_up_5cm.toml", 60, 28, 36);
}
TEST(BlindTerrain, Quadruped3DBound) {
  expect_blind({"quadruped3d.toml", "bound", 1.0}, {0, 0, 3, 0, 10}, {0, 0, 0, 0, 1});
}
// The bound's liftoffs scatter (2D, flat: 1.35 +- 0.12 m/s, up to 1.65), and
// on rough ground a strong one flies long enough to pitch the body over
// (seed 1 at 25.8 s: 1.76 m/s, -38 deg before the front pair lands). With
// the stance's push stopped once the body rises at 1.3 m/s
// (controller.track_thrust_cutoff_speed, an option) the 2D bound fell 3 of
// 80 runs on 2 cm rough ground against 10. Bands: the measured counts give
// or take a few runs.
TEST(BlindTerrain, ThePlanarBoundFallsLessOnRoughGroundWithItsThrustCutOff) {
  expect_fewer_falls({"quadruped2d.toml", "bound", 1.0}, {{"controller.track_thrust_cutoff_speed", "1.3"}}, {},
                     "rough_2cm.toml", 80, 5, 7);
}
// The 2D trot with its tracking gains (robots/quadruped2d.toml's
// [gait.trot.controller], which settle its step changes): before them it
// fell 3, 0, 0, 8, 0 times and stalled 3, 0, 20, 2, 2 times.
TEST(BlindTerrain, Quadruped2DTrot) {
  expect_blind({"quadruped2d.toml", "trot", 1.0}, {1, 0, 4, 1, 2}, {2, 1, 16, 0, 2});
}
// The 3D trot with its stance pitch torque held within 150 N m in tracking
// mode (controller.track_pitch_torque_limit; inf in the shipped file): the
// descent falls 0 against 9, the step down 0 against 1, the rest as shipped
// (README, Driving).
TEST(BlindTerrain, Quadruped3DTrotWithItsPitchTorqueLimited) {
  expect_blind({"quadruped3d.toml", "trot", 1.0, false, {{"controller.track_pitch_torque_limit", "150"}}},
               {2, 0, 16, 0, 2}, {0, 0, 1, 0, 0});
}
// --adapt-to-ground (control/ground_adaptation.hpp), the trot's: the body
// parallel to its last footholds and a liftoff speed servo. Falls and stalls
// on the climb: 3D 19 -> 3, 2D 20 -> 6; the descent: 9 -> 1, 10 -> 4. The
// 3D step up costs: 6 against 2 (40 runs: 10 against 3; README, Terrain).
TEST(BlindTerrain, Quadruped3DTrotAdaptingToTheGround) {
  expect_blind({"quadruped3d.toml", "trot", 1.0, true}, {6, 0, 3, 1, 2});
}
// In 2D since its tracking gains (before them: falls 1, 0, 2, 1, 2; stalls
// 2, 0, 4, 3, 0): rough ground is their cost.
TEST(BlindTerrain, Quadruped2DTrotAdaptingToTheGround) {
  expect_blind({"quadruped2d.toml", "trot", 1.0, true}, {2, 2, 2, 0, 6}, {2, 0, 4, 0, 1});
}
TEST(BlindTerrain, Quadruped2DBound) { expect_blind({"quadruped2d.toml", "bound", 1.0}, {0, 0, 1, 0, 3}); }

}  // namespace
}  // namespace hopsim
