// Runs on a terrain (run with --terrain): the height grid stands in for the
// plane, heights are measured above the ground under the robot, a gap ends
// the run, and the summary says how far the robot got.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/run/run.hpp"
#include "hopsim/run/simulation.hpp"
#include "hopsim/terrain/terrain_file.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {
using test::forward;
using test::shipped_robot;

std::shared_ptr<const Terrain> terrain_of(const std::string& text, int dim) {
  return std::make_shared<const Terrain>(parse_terrain(text, "test.toml"), dim);
}

Summary run_on(const RobotSpec& spec, std::shared_ptr<const Terrain> terrain, double duration_s,
               const std::string& gait = "") {
  RunRequest request;
  request.command = forward(spec.controller.default_speed());
  request.gait = gait;
  request.duration_s = duration_s;
  request.terrain = std::move(terrain);
  return run_simulation(spec, request).summary;
}

TEST(TerrainRun, FlatTerrainHopsAsThePlaneDoes) {
  const RobotSpec spec = shipped_robot("monopod2d.toml");
  const Summary plane = run_on(spec, nullptr, 20);
  const Summary flat = run_on(spec, terrain_of("", 2), 20);
  EXPECT_FALSE(flat.number("fell"));
  // The grid's contacts differ from the plane's by rounding, which hopping
  // grows (SPEC section 2): measured 0.613 against 0.614 m apex and 0.626
  // against 0.623 m/s, so the bands are a few times those differences.
  EXPECT_NEAR(flat.number("apex_median_m"), plane.number("apex_median_m"), 0.005);
  EXPECT_NEAR(flat.number("speed_x_mean_mps"), plane.number("speed_x_mean_mps"), 0.02);
  EXPECT_EQ(flat.number("touchdowns_in_gaps"), 0);
  EXPECT_GT(flat.number("touchdowns"), 35) << "about 42 hops in 20 s";
  EXPECT_TRUE(std::isnan(plane.number("touchdowns"))) << "the plane's summary has no terrain fields";
}

TEST(TerrainRun, HeightsAreAboveTheGroundUnderTheRobot) {
  // A plateau 0.3 m up under the start: the robot starts raised by it and
  // hops as high above it as above the plane (measured 0.618 against 0.614 m
  // for the monopod, 0.596 against 0.597 m for the trot).
  const std::string plateau = "[[step]]\nx_m = -5\nheight_m = 0.3\n";
  const RobotSpec monopod = shipped_robot("monopod2d.toml");
  const Summary raised = run_on(monopod, terrain_of(plateau, 2), 20);
  EXPECT_FALSE(raised.number("fell"));
  EXPECT_EQ(raised.number("ground_end_m"), 0.3);
  EXPECT_NEAR(raised.number("apex_median_m"), run_on(monopod, nullptr, 20).number("apex_median_m"), 0.01);
  const RobotSpec quadruped = shipped_robot("quadruped3d.toml");
  const Summary trot = run_on(quadruped, terrain_of(plateau, 3), 20, "trot");
  EXPECT_FALSE(trot.number("fell"));
  EXPECT_NEAR(trot.number("apex_median_m"), run_on(quadruped, nullptr, 20, "trot").number("apex_median_m"), 0.01);
}

constexpr const char* kFootInGap = "a foot fell into a gap (its whole cap below the ground's rim)";

TEST(TerrainRun, AFootInAGapEndsTheRun) {
  // The thesis's monopod runs at 0.62 m/s, blind: it reaches the gap at 3 m
  // near 4.8 s and its foot drops in.
  const Summary run = run_on(shipped_robot("monopod2d.toml"), terrain_of("[[gap]]\nfrom_x_m = 3\nto_x_m = 3.3\n", 2), 20);
  EXPECT_TRUE(run.number("fell"));
  EXPECT_EQ(run.text("fall_reason"), kFootInGap);
  EXPECT_LT(run.number("fall_time_s"), 6);
  EXPECT_NEAR(run.number("x_end_m"), 3.1, 0.3);
}

// The height field's contacts push straight up. A foot that dropped into a
// gap and then met its far wall was thrown out with the robot at 20 m/s (the
// biped planned at 1.5 m/s over gaps_30cm.toml, seed 10: its foot 0.3 m
// down at 4.75 s, "left the sane envelope" at 6.2 s). The run now ends when
// the foot drops in, before the wall. (Planned with its speed alone: its
// stance push, since, lands that run clear.)
TEST(TerrainRun, AFootThatDropsIntoAGapFallsBeforeTheWallThrowsItOut) {
  RunRequest request;
  request.command = forward(1.5);
  request.duration_s = 10;
  request.initial = perturbed_start(2, 10, 0.01);
  request.terrain = std::make_shared<const Terrain>(
      load_terrain(std::string(HOPSIM_SOURCE_DIR) + "/robots/terrain/gaps_30cm.toml"), 2);
  request.plan_footholds = true;
  const Summary run =
      run_simulation(shipped_robot("biped.toml", {{"controller.track", "true"},
                                                  {"controller.foothold_push_down", "0"},
                                                  {"controller.foothold_push_up", "0"}}),
                     request).summary;
  EXPECT_TRUE(run.number("fell"));
  EXPECT_EQ(run.text("fall_reason"), kFootInGap);
  EXPECT_LT(run.number("fall_time_s"), 4.75);
  EXPECT_NEAR(run.number("x_end_m"), 4.1, 0.2) << "over the gap from 4.0 to 4.3 m";
}

TEST(TerrainRun, TheStartMustBeOnTheGround) {
  const RobotSpec spec = shipped_robot("quadruped3d.toml");
  try {
    check_terrain_start(*terrain_of("[[gap]]\nfrom_x_m = 0.1\nto_x_m = 0.5\n", 3), spec);
    FAIL() << "a foot over a gap";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("test.toml: a gap lies under the robot's start", 0), 0u) << e.what();
  }
  try {
    check_terrain_start(*terrain_of("[extent]\nfrom_x_m = 1\nto_x_m = 30\n", 3), spec);
    FAIL() << "outside the extent";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "test.toml: the robot starts at (0, 0) m, outside the extent");
  }
  EXPECT_NO_THROW(check_terrain_start(*terrain_of("[[gap]]\nfrom_x_m = 1\nto_x_m = 1.3\n", 3), spec));
}

TEST(TerrainRun, LeavingTheExtentIsAFall) {
  const Summary run = run_on(shipped_robot("monopod2d.toml"), terrain_of("[extent]\nto_x_m = 2\n", 2), 10);
  EXPECT_TRUE(run.number("fell"));
  EXPECT_NE(run.find("fall_reason"), nullptr);
  EXPECT_EQ(std::get<std::string>(*run.find("fall_reason")), "left the terrain's extent (test.toml)");
}

// Planning (--plan-footholds) leaves a run alone where no foothold is at
// risk: with the only gap 500 m away, every flight's speed offset is 0 and
// the run is the blind run, step for step.
TEST(TerrainRun, PlannedFootholdsChangeNothingFarFromAnyGap) {
  for (const char* file : {"monopod2d.toml", "biped.toml"}) {
    const RobotSpec spec = shipped_robot(file, {{"controller.track", "true"}});
    RunRequest request;
    request.command = forward(1.0);
    request.duration_s = 8;
    request.terrain = terrain_of("[[gap]]\nfrom_x_m = 500\nto_x_m = 500.3\n", 2);
    const Summary blind = run_simulation(spec, request).summary;
    request.plan_footholds = true;
    const Summary planned = run_simulation(spec, request).summary;
    EXPECT_EQ(planned.number("x_end_m"), blind.number("x_end_m")) << file;
    EXPECT_EQ(planned.number("apex_median_m"), blind.number("apex_median_m")) << file;
    EXPECT_EQ(planned.number("touchdowns"), blind.number("touchdowns")) << file;
  }
}

TEST(TerrainRun, PlanningFootholdsNeedsATerrainAndAPlanarHopper) {
  Simulation plane(shipped_robot("monopod2d.toml"), forward(0.5));
  EXPECT_THROW(plane.plan_footholds(), InputError);
  Simulation quadruped(shipped_robot("quadruped2d.toml"), forward(0.5), {}, "trot", terrain_of("", 2));
  EXPECT_THROW(quadruped.plan_footholds(), InputError);
}

}  // namespace
}  // namespace hopsim
