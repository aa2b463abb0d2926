// The quadruped's gaits, judged by window statistics of perturbed ensembles
// (hopping is chaotic beyond ~5 s, SPEC section 2): each gait that holds must
// not fall in any run, must run forward and straight, and must land each
// pair's two feet together.
//
// Bands come from measured ensembles (20 runs of 60 s, seeds 1-20, spin
// amplitude 0.01 rad/s; `./quadruped --gait G --dim D --duration 60
// --perturb-seed N`), widened by about their own width again: a change in the
// laws moves these figures far more, rounding-level differences between
// builds do not. Each spec loads for its gait (its [gait.<name>.*] values).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ensemble.hpp"
#include "hopsim/spec/gait.hpp"
#include "hopsim/run/run.hpp"
#include "hopsim/run/telemetry.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

// Per-foot touchdowns (filtered phase edges, step numbers) of one run.
class TouchdownWatcher final : public StepObserver {
 public:
  void on_step(const Simulation& sim) override {
    const Estimate& e = sim.estimate();
    for (int i = 0; i < e.leg_count; ++i)
      if (e.legs[i].edge.touchdown) touchdowns[i].push_back(sim.steps());
  }
  std::array<std::vector<long>, kMaxLegs> touchdowns;
};

// How far apart (in steps) the feet of a group (a pair, in these gaits)
// land: for each touchdown of one foot, the nearest touchdown of a partner.
struct SyncStats {
  long touchdowns = 0, max_gap = 0;

  void add(const TouchdownWatcher& w, const Gait& gait) {
    for (const auto& group : gait.groups) {
      // Every ordered pair of the group's legs (both ways round), so a foot
      // that misses its partner's stance shows up.
      for (int mine : group) {
        for (int partner : group) {
          if (partner == mine) continue;
          for (long t : w.touchdowns[mine]) {
            long gap = 1 << 20;
            for (long u : w.touchdowns[partner]) gap = std::min(gap, std::abs(t - u));
            ++touchdowns;
            max_gap = std::max(max_gap, gap);
          }
        }
      }
    }
  }
};

// A perturbed ensemble and how far apart its pairs' feet landed.
struct Ensemble : test::Ensemble {
  SyncStats sync;
};

using test::forward_at_max_speed;
using test::telemetry_bytes;

// The ensemble of the gait the spec was loaded for.
Ensemble run_ensemble(const RobotSpec& spec, int runs = 20, double duration_s = 60) {
  std::vector<std::unique_ptr<TouchdownWatcher>> watchers;
  Ensemble e;
  static_cast<test::Ensemble&>(e) =
      test::run_ensemble(spec, test::forward_run(spec, duration_s, spec.gait), runs, 0.01, [&](int) {
        watchers.push_back(std::make_unique<TouchdownWatcher>());
        return watchers.back().get();
      });
  for (const auto& watcher : watchers) e.sync.add(*watcher, gait_named(spec.gait));
  return e;
}

// The 5 ms design step (sim.step = 0.005) with the settings that hold there:
// at 5 ms the shipped k4 = 300 flips the stance torque's sign every step, the
// full flight force ks*(l_s + max) slams the slider through its stop, and with
// k3 800 the bound falls 4/20 (3D) and 6/20 (2D).
const std::vector<Override> kDesignStep = {{"sim.step", "0.005"},
                                           {"controller.k3", "600"},
                                           {"controller.k4", "200"},
                                           {"controller.k5", "40"},
                                           {"controller.flight_force_limit", "200"}};

// The acceptance: forward faster than 0.5 m/s and no faster than the
// command + 20 %, yaw at the end within 15 deg, lateral drift under 1 m.
void expect_acceptance(const Ensemble& e, const RobotSpec& spec) {
  EXPECT_EQ(e.falls, 0);
  EXPECT_GT(e.min("speed_x_mean_mps"), 0.5);
  EXPECT_LE(e.max("speed_x_mean_mps"), 1.2 * spec.controller.max_speed);
  EXPECT_LT(e.max_abs("yaw_end_deg"), 15);
  EXPECT_LT(e.max_abs("drift_y_m"), 1);
}

// The two virtual legs take turns: as many stances each, about one per 0.68 s cycle.
void expect_pairs_alternate(const Ensemble& e, double min_stances) {
  test::expect_alternating(e, "stance_count_pair1", "stance_count_pair2", min_stances);
}

// One gait and dimension with its measured bands.
struct Band {
  const char* key;
  double low, high;  // every run inside [low, high]
};
struct Bound {
  const char* key;
  double limit;  // every run's |value| below it; 0: exactly 0
};
struct GaitCase {
  const char* file;
  const char* gait;
  double min_stances;  // per pair in 60 s
  std::vector<Band> bands;
  std::vector<Bound> bounds;
  std::vector<Override> overrides = {};  // on the shipped file
};

void PrintTo(const GaitCase& c, std::ostream* out) { *out << c.file << " " << c.gait; }

class Gaits : public testing::TestWithParam<GaitCase> {};

TEST_P(Gaits, HoldForAMinuteInEveryPerturbedRun) {
  const GaitCase& c = GetParam();
  const RobotSpec spec = test::shipped_robot(c.file, c.overrides, c.gait);
  const Ensemble e = run_ensemble(spec);
  expect_acceptance(e, spec);
  expect_pairs_alternate(e, c.min_stances);
  for (const Band& band : c.bands) EXPECT_ALL_IN(e, band.key, band.low, band.high);
  for (const Bound& bound : c.bounds) {
    if (bound.limit == 0)
      EXPECT_EQ(e.max_abs(bound.key), 0) << bound.key;
    else
      EXPECT_LT(e.max_abs(bound.key), bound.limit) << bound.key;
  }
}

std::string case_name(const testing::TestParamInfo<GaitCase>& info) {
  return std::string(info.param.gait) + (info.param.file[9] == '3' ? "3D" : "2D");
}

// The shipped 4 ms step.
INSTANTIATE_TEST_SUITE_P(
    At4ms, Gaits,
    testing::Values(
        // Trot 3D. Measured: 87-89 stances per pair; 0.994-1.084 m/s for the 1.2
        // command (the k6 placement settles short of it); pitch RMS 0.39-0.46 deg,
        // roll RMS 0.23-0.31 deg (it trots level); |yaw_end| <= 0.98 deg (stance
        // yaw servo 100/30), |drift_y| <= 0.31 m; apex 0.593-0.597 m, 0.340-0.344 s
        // between touchdowns, 0.076-0.080 s stance per pair.
        GaitCase{"quadruped3d.toml", "trot", 84,
                 {{"speed_x_mean_mps", 0.95, 1.12}, {"pitch_rms_deg", 0.32, 0.50}, {"roll_rms_deg", 0.15, 0.36},
                  {"apex_median_m", 0.585, 0.605}, {"hop_period_median_s", 0.33, 0.35},
                  {"stance_time_median_s", 0.07, 0.09}},
                 {{"yaw_end_deg", 1.5}, {"drift_y_m", 0.7}}},
        // Pace 3D. Seeds 1-100 hold, also with 0.05 rad/s spins (20 runs) and over
        // 120 s (20 runs). Measured: 90-91 stances; 0.951-1.000 m/s; it rocks about
        // x as a pace does, roll RMS 8.52-8.69 deg swinging to 15.5-17.3 deg, while
        // pitch stays level (RMS 0.39-0.42 deg); |yaw_end| <= 8.8 deg, |drift_y| <=
        // 0.13 m; apex 0.549-0.551 m (the pace's lower extension force), period
        // 0.328-0.332 s.
        GaitCase{"quadruped3d.toml", "pace", 86,
                 {{"speed_x_mean_mps", 0.90, 1.05}, {"roll_rms_deg", 8.3, 8.9}, {"roll_max_abs_deg", 13.5, 19.5},
                  {"pitch_rms_deg", 0.36, 0.45}, {"apex_median_m", 0.545, 0.555},
                  {"hop_period_median_s", 0.32, 0.34}},
                 {{"yaw_end_deg", 13}, {"drift_y_m", 0.3}}},
        // Bound 3D. Seeds 1-100 hold, also with 0.05 rad/s spins (20 runs); before a
        // foot not yet down kept its partner's angle, seeds 1-100 fell 4 times (at
        // 8.8-18.5 s). Measured: 83-85 stances; 1.109-1.125 m/s; pitch RMS
        // 9.41-9.90 deg, swinging to 20.3-21.6 deg (Raibert's bound: about +-20);
        // mirror-symmetric about x-z, so the initial roll and yaw spins die out:
        // roll RMS < 3e-12 deg, |yaw_end| < 1e-11 deg, |drift_y| <= 0.006 m; apex
        // 0.569-0.581 m (the body rises less than in the trot), period 0.360-0.372 s.
        GaitCase{"quadruped3d.toml", "bound", 80,
                 {{"speed_x_mean_mps", 1.095, 1.14}, {"pitch_rms_deg", 8.9, 10.4}, {"pitch_max_abs_deg", 19, 23},
                  {"apex_median_m", 0.555, 0.595}, {"hop_period_median_s", 0.35, 0.38}},
                 {{"roll_rms_deg", 0.1}, {"yaw_end_deg", 0.1}, {"drift_y_m", 0.02}}},
        // Trot 2D. Measured: 88-89 stances; 0.895-0.949 m/s; pitch RMS 0.408-0.424
        // deg (level); planar by symmetry, nothing leaves the x-z plane; apex
        // 0.591-0.594 m, period 0.336-0.340 s.
        GaitCase{"quadruped2d.toml", "trot", 84,
                 {{"speed_x_mean_mps", 0.87, 1.05}, {"pitch_rms_deg", 0.38, 0.45}, {"apex_median_m", 0.58, 0.60},
                  {"hop_period_median_s", 0.33, 0.35}},
                 {{"drift_y_m", 0}, {"roll_rms_deg", 0}}},
        // Bound 2D. Seeds 1-80: no fall. Measured: 83-85 stances; 1.110-1.122 m/s;
        // pitch RMS 9.47-9.80 deg, swinging to 20.2-21.9 deg, leaning back 4.0-5.1
        // deg on average; apex 0.568-0.583 m, period 0.358-0.376 s.
        GaitCase{"quadruped2d.toml", "bound", 80,
                 {{"speed_x_mean_mps", 1.095, 1.14}, {"pitch_rms_deg", 9.0, 10.3}, {"pitch_max_abs_deg", 19, 23},
                  {"pitch_mean_deg", -6.0, -3.1}, {"apex_median_m", 0.555, 0.60},
                  {"hop_period_median_s", 0.345, 0.39}},
                 {}}),
    case_name);

// The 5 ms design step: with the shipped files the 3D trot falls in every run
// within 3.4 s; kDesignStep's k3 600, k4 200, k5 40 and 200 N flight-force cap
// hold all five combinations. Measured (20 runs of 60 s): trot 3D 0.961-1.019
// m/s, pitch RMS 0.51-0.63 deg; pace 0.903-0.996, 0.51-0.61 (roll RMS
// 10.6-10.8); bound 3D 1.065-1.101, 10.5-10.9; trot 2D 0.886-0.935, 0.50-0.54;
// bound 2D 1.083-1.101, 10.5-10.7; pairs alternate, 83-90 stances each. Bands:
// the measured ranges widened by about their width.
INSTANTIATE_TEST_SUITE_P(
    At5ms, Gaits,
    testing::Values(
        GaitCase{"quadruped3d.toml", "trot", 80, {{"speed_x_mean_mps", 0.90, 1.08}, {"pitch_rms_deg", 0.40, 0.75}},
                 {}, kDesignStep},
        GaitCase{"quadruped3d.toml", "pace", 80, {{"speed_x_mean_mps", 0.81, 1.09}, {"pitch_rms_deg", 0.41, 0.71}},
                 {}, kDesignStep},
        GaitCase{"quadruped3d.toml", "bound", 80, {{"speed_x_mean_mps", 1.03, 1.14}, {"pitch_rms_deg", 10.0, 11.4}},
                 {}, kDesignStep},
        GaitCase{"quadruped2d.toml", "trot", 80, {{"speed_x_mean_mps", 0.84, 0.98}, {"pitch_rms_deg", 0.46, 0.59}},
                 {}, kDesignStep},
        GaitCase{"quadruped2d.toml", "bound", 80, {{"speed_x_mean_mps", 1.06, 1.12}, {"pitch_rms_deg", 10.2, 10.9}},
                 {}, kDesignStep}),
    case_name);

TEST(Quadruped, PairsLandTheirTwoFeetTogether) {
  // Both legs of a pair servo to the same angle and length in flight, so they
  // land within a step or two (Raibert 1986). A bound pair shares its hips'
  // x (in 2D one hip point): exactly together. A trot pair is diagonal, so
  // body roll and pitch at touchdown part its feet by a step or two.
  struct Case {
    const char* file;
    const char* gait;
    long max_gap;  // steps between the two touchdowns of a pair
  };
  // Measured (5 runs x 60 s each): bound 2D/3D every touchdown in the same
  // step; trot 2D and 3D all within 1 step (about half in the same step);
  // pace within 1 step but 4 of 1818 touchdowns, which were 2 apart (its
  // fore-aft pair lands one foot first when the body pitches).
  for (const Case& c : {Case{"quadruped2d.toml", "bound", 0}, Case{"quadruped3d.toml", "bound", 0},
                        Case{"quadruped2d.toml", "trot", 1}, Case{"quadruped3d.toml", "trot", 1},
                        Case{"quadruped3d.toml", "pace", 2}}) {
    SCOPED_TRACE(std::string(c.file) + " " + c.gait);
    const Ensemble e = run_ensemble(test::shipped_robot(c.file, {}, c.gait), 5, 60);
    EXPECT_EQ(e.falls, 0);
    EXPECT_GT(e.sync.touchdowns, 5 * 4 * 80);  // four feet, ~84-89 stances each per run
    EXPECT_LE(e.sync.max_gap, c.max_gap);
  }
}

TEST(Quadruped, SameRunTwiceGivesIdenticalTelemetry) {
  for (const std::string gait : {"trot", "pace", "bound"}) {
    const RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, gait);
    RunRequest request;
    request.command = forward_at_max_speed(spec);
    request.initial = perturbed_start(spec.dim, 7, 0.01);
    request.gait = gait;
    request.duration_s = 10;
    const std::string first = telemetry_bytes(spec, request);
    const std::string second = telemetry_bytes(spec, request);
    EXPECT_GT(first.size(), 10000u) << gait;
    EXPECT_TRUE(first == second) << gait << ": telemetry differs between identical runs";
  }
}

}  // namespace
}  // namespace hopsim
