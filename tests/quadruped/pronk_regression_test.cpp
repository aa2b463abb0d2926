// The pronk (issue 13 item 3): every leg in one group, in 2D and 3D, in
// thesis mode and tracking mode at 0, 0.5 and 1.0 m/s, 20 perturbed runs of
// 60 s each (seeds 1-20, 0.01 rad/s spins; `./quadruped --gait pronk --dim D
// --speed V [--track] --duration 60 --perturb-seed N`). Every case must not
// fall; the bands are the measured ranges widened by about their width.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ensemble.hpp"
#include "hopsim/run/gait_statistics.hpp"
#include "hopsim/run/run.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

// How far apart (steps) the four feet land in each stance: the first and the
// last foot's first contact while the group stands (as GaitStatistics judges it).
class LandingSpread final : public StepObserver {
 public:
  void on_step(const Simulation& sim) override {
    const Estimate& e = sim.estimate();
    bool ground = false;
    for (int leg = 0; leg < 4; ++leg) ground = ground || e.legs[leg].phase == Phase::Ground;
    if (ground && !open_) {
      open_ = true;
      first_touch_.fill(-1);
    }
    if (!open_) return;
    for (int leg = 0; leg < 4; ++leg)
      if (first_touch_[leg] < 0 && sim.sensors().legs[leg].foot_contact) first_touch_[leg] = sim.steps();
    if (ground) return;
    open_ = false;
    ++stances;
    const auto [low, high] = std::minmax_element(first_touch_.begin(), first_touch_.end());
    if (*low >= 0 && *high - *low <= kGroupTouchdownSpread) ++together;
  }
  long stances = 0, together = 0;

 private:
  bool open_ = false;
  std::array<long, 4> first_touch_{};
};

struct Band {
  const char* key;
  double low, high;  // every run inside [low, high]
};
struct PronkCase {
  const char* file;
  bool tracking;
  double speed;                // m/s, the command
  double min_together;         // fraction of stances whose four feet land within kGroupTouchdownSpread steps
  std::vector<Band> bands;
};

void PrintTo(const PronkCase& c, std::ostream* out) {
  *out << c.file << (c.tracking ? " tracking " : " thesis ") << c.speed;
}

class Pronk : public testing::TestWithParam<PronkCase> {};

TEST_P(Pronk, HoldsForAMinuteInEveryPerturbedRun) {
  const PronkCase& c = GetParam();
  const RobotSpec spec = test::shipped_robot(
      c.file, c.tracking ? std::vector<Override>{{"controller.track", "true"}} : std::vector<Override>{}, "pronk");
  RunRequest request = test::forward_run(spec, 60, "pronk");
  request.command.velocity = {c.speed, 0};
  std::vector<std::unique_ptr<LandingSpread>> spreads;
  const test::Ensemble e = test::run_ensemble(spec, request, 20, 0.01, [&](int) {
    spreads.push_back(std::make_unique<LandingSpread>());
    return spreads.back().get();
  });
  long stances = 0, together = 0;
  for (const auto& s : spreads) {
    stances += s->stances;
    together += s->together;
  }
  std::printf("%s: falls %d, speed %.3f..%.3f m/s, pitch RMS %.2f..%.2f deg, apex %.3f..%.3f m, together %ld/%ld\n",
              testing::PrintToString(c).c_str(), e.falls, e.min("speed_x_mean_mps"), e.max("speed_x_mean_mps"),
              e.min("pitch_rms_deg"), e.max("pitch_rms_deg"), e.min("apex_median_m"), e.max("apex_median_m"),
              together, stances);
  EXPECT_EQ(e.falls, 0);
  EXPECT_GE(static_cast<double>(together), c.min_together * static_cast<double>(stances));
  for (const Band& band : c.bands) EXPECT_ALL_IN(e, band.key, band.low, band.high);
  if (spec.dim == 3) {
    EXPECT_LT(e.max_abs("yaw_end_deg"), 1);
    EXPECT_LT(e.max_abs("drift_y_m"), 0.1);
  }
}

std::string case_name(const testing::TestParamInfo<PronkCase>& info) {
  std::string name = info.param.file[9] == '3' ? "3D" : "2D";
  name += info.param.tracking ? "Tracking" : "Thesis";
  name += info.param.speed == 0 ? "InPlace" : info.param.speed < 0.75 ? "Half" : "One";
  return name;
}

// Measured (the test prints each case's figures): no fall in any case.
// In place the spins die out (pitch RMS < 1e-12 deg) and the body hops
// 0.662-0.666 m high every 0.476-0.480 s. Tracking holds the command
// within 0.001 m/s, pitching 2.3-2.6 deg RMS at 0.5 m/s and 3.7 at 1.0.
// Thesis mode runs short of its command (the k6 placement: 0.40 m/s told
// 0.5, 0.81 told 1.0), pitching 2.2-2.4 and 2.9-3.0 deg RMS. The four feet
// land within 2 steps in at least 99 % of the stances (3D tracking at 0.5:
// 2476 of 2502; at 1.0: 2637 of 2639).
INSTANTIATE_TEST_SUITE_P(
    Shipped, Pronk,
    testing::Values(
        PronkCase{"quadruped3d.toml", false, 0.0, 0.99,
                  {{"speed_x_mean_mps", -0.01, 0.01}, {"pitch_rms_deg", 0, 0.5}, {"apex_median_m", 0.655, 0.675},
                   {"hop_period_median_s", 0.47, 0.49}}},
        PronkCase{"quadruped3d.toml", false, 0.5, 0.97,
                  {{"speed_x_mean_mps", 0.39, 0.41}, {"pitch_rms_deg", 2.0, 2.7}, {"apex_median_m", 0.655, 0.675}}},
        PronkCase{"quadruped3d.toml", false, 1.0, 0.97,
                  {{"speed_x_mean_mps", 0.79, 0.83}, {"pitch_rms_deg", 2.7, 3.2}, {"pitch_max_abs_deg", 6.3, 7.3},
                   {"apex_median_m", 0.64, 0.66}}},
        PronkCase{"quadruped3d.toml", true, 0.0, 0.99,
                  {{"speed_x_mean_mps", -0.01, 0.01}, {"pitch_rms_deg", 0, 0.5}, {"apex_median_m", 0.655, 0.675}}},
        PronkCase{"quadruped3d.toml", true, 0.5, 0.97,
                  {{"speed_x_mean_mps", 0.495, 0.505}, {"pitch_rms_deg", 2.1, 2.9}, {"apex_median_m", 0.655, 0.67}}},
        PronkCase{"quadruped3d.toml", true, 1.0, 0.98,
                  {{"speed_x_mean_mps", 0.995, 1.005}, {"pitch_rms_deg", 3.6, 3.8}, {"apex_median_m", 0.625, 0.64}}},
        PronkCase{"quadruped2d.toml", false, 0.0, 0.99,
                  {{"speed_x_mean_mps", -0.01, 0.01}, {"pitch_rms_deg", 0, 0.5}, {"apex_median_m", 0.655, 0.675},
                   {"hop_period_median_s", 0.47, 0.49}}},
        PronkCase{"quadruped2d.toml", false, 0.5, 0.97,
                  {{"speed_x_mean_mps", 0.39, 0.41}, {"pitch_rms_deg", 2.0, 2.7}, {"apex_median_m", 0.655, 0.675}}},
        PronkCase{"quadruped2d.toml", false, 1.0, 0.97,
                  {{"speed_x_mean_mps", 0.79, 0.83}, {"pitch_rms_deg", 2.7, 3.2}, {"pitch_max_abs_deg", 6.3, 7.3},
                   {"apex_median_m", 0.64, 0.66}}},
        PronkCase{"quadruped2d.toml", true, 0.0, 0.99,
                  {{"speed_x_mean_mps", -0.01, 0.01}, {"pitch_rms_deg", 0, 0.5}, {"apex_median_m", 0.655, 0.675}}},
        PronkCase{"quadruped2d.toml", true, 0.5, 0.97,
                  {{"speed_x_mean_mps", 0.495, 0.505}, {"pitch_rms_deg", 2.1, 2.9}, {"apex_median_m", 0.655, 0.67}}},
        PronkCase{"quadruped2d.toml", true, 1.0, 0.98,
                  {{"speed_x_mean_mps", 0.995, 1.005}, {"pitch_rms_deg", 3.6, 3.8}, {"apex_median_m", 0.625, 0.64}}}),
    case_name);

}  // namespace
}  // namespace hopsim
