// The biped's behaviour, judged by window statistics of perturbed ensembles
// (hopping is chaotic beyond ~5 s, SPEC section 2): it must not fall, must
// alternate its legs, and must run forward.
//
// Bands come from measured ensembles (20 runs of 60 s, seeds 1-20, spin
// amplitude 0.01 rad/s; `./biped --duration 60 --perturb-seed N`), widened by
// about their own width again: a change in the laws moves these figures far
// more, rounding-level differences between builds do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "ensemble.hpp"
#include "hopsim/run/run.hpp"
#include "hopsim/run/telemetry.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

using test::Ensemble;
using test::forward_at_max_speed;
using test::telemetry_bytes;

Ensemble run_ensemble(const RobotSpec& spec, int runs, double duration_s) {
  return test::run_ensemble(spec, test::forward_run(spec, duration_s), runs);
}

void expect_alternating(const Ensemble& e, long min_stances) {
  test::expect_alternating(e, "stance_count_leg1", "stance_count_leg2", min_stances);
}

TEST(Biped, HopsForwardForAMinuteOnAlternatingLegsInEveryPerturbedRun) {
  const Ensemble e = run_ensemble(test::shipped_robot("biped.toml"), 20, 60);
  EXPECT_EQ(e.falls, 0);
  // Measured 88-89 stances of each leg in 60 s (a stance every 0.34 s, the legs taking turns).
  expect_alternating(e, 80);
  // The floor is 0.3 m/s; measured 1.066-1.069 m/s (the command is 1.5: the
  // k5 term and the k6 placement settle about 30 % short of it).
  EXPECT_GE(e.min("speed_x_mean_mps"), 0.3);
  EXPECT_ALL_IN(e, "speed_x_mean_mps", 1.06, 1.075);
  // Measured -2.410 to -2.396 deg: it leans back while running forward.
  EXPECT_ALL_IN(e, "pitch_mean_deg", -2.43, -2.38);
  // Measured 2.397-2.411 deg (the lean itself; the swing about it is small).
  EXPECT_ALL_IN(e, "pitch_rms_deg", 2.38, 2.43);
  // Measured 0.690-0.695 m (median apex of each run's flights; body starts at 0.6 m).
  EXPECT_ALL_IN(e, "apex_median_m", 0.685, 0.700);
  // Measured 0.336-0.344 s between touchdowns of either foot (4 ms steps).
  EXPECT_ALL_IN(e, "hop_period_median_s", 0.33, 0.35);
}

TEST(Biped, HoldsAtTheDesignStepOf5ms) {
  // The thesis ran the biped at 4 ms; the suite's design step is 5 ms.
  // Measured: no fall, 87-89 stances per leg, 1.057-1.060 m/s.
  const Ensemble e = run_ensemble(test::shipped_robot("biped.toml", {{"sim.step", "0.005"}}), 20, 60);
  EXPECT_EQ(e.falls, 0);
  expect_alternating(e, 80);
  EXPECT_GE(e.min("speed_x_mean_mps"), 0.3);
}

TEST(Biped, StiffReferenceWorldNeedsTheRaisedStanceGain) {
  // The reference's world CFM 1e-10: contact chatter returns and the thesis's gains fall
  // (SPEC section 4: ~6 s, 9 of 10). Measured 17/20 within 60 s, the first at 5.7 s.
  const Ensemble thesis = run_ensemble(test::shipped_robot("biped.toml", {{"world.cfm", "1e-10"}}), 20, 60);
  EXPECT_GE(thesis.falls, 10);
  // k5 = 100 holds there (SPEC: 0/20 in the reference). Measured 0/20, 0.647-0.657 m/s,
  // pitch mean -4.39 to -4.34 deg: slower and leaning further back.
  const Ensemble raised =
      run_ensemble(test::shipped_robot("biped.toml", {{"world.cfm", "1e-10"}, {"controller.k5", "100"}}), 20, 60);
  EXPECT_EQ(raised.falls, 0);
  EXPECT_ALL_IN(raised, "speed_x_mean_mps", 0.60, 0.70);
  EXPECT_ALL_IN(raised, "pitch_mean_deg", -4.6, -4.1);
}

// Watches the leg states and the raw foot contacts of a run.
class GaitWatcher final : public StepObserver {
 public:
  void on_step(const Simulation& sim) override {
    const int state = sim.trace().leg_state;
    if (state == 0) return;  // fallen: no command
    if (last_state_ != 0 && state != last_state_) {
      ++transitions;
      if (state != last_state_ % 4 + 1) ++out_of_order;
    }
    last_state_ = state;
    const int resting = state == 1 || state == 2 ? 1 : 0;
    if ((state == 2 || state == 4) && sim.sensors().legs[resting].foot_contact) ++resting_foot_contacts;
  }
  long transitions = 0, out_of_order = 0, resting_foot_contacts = 0;

 private:
  int last_state_ = 0;
};

TEST(Biped, LegStatesCycleAndTheRestingFootStaysUp) {
  const RobotSpec spec = test::shipped_robot("biped.toml");
  for (int seed : {1, 2, 3}) {
    GaitWatcher watcher;
    RunRequest request;
    request.command = forward_at_max_speed(spec);
    request.initial = perturbed_start(spec.dim, seed, 0.01);
    request.duration_s = 30;
    const Summary s = run_simulation(spec, request, &watcher).summary;
    EXPECT_EQ(s.number("fell"), 0);
    EXPECT_EQ(watcher.out_of_order, 0);  // only 1 -> 2 -> 3 -> 4 -> 1
    // Measured ~176 transitions in 30 s (four per pair of hops).
    EXPECT_GT(watcher.transitions, 160);
    // The medium limit keeps the retracted foot off the ground while the other stands.
    EXPECT_EQ(watcher.resting_foot_contacts, 0);
  }
}

TEST(Biped, SameRunTwiceGivesIdenticalTelemetry) {
  const RobotSpec spec = test::shipped_robot("biped.toml");
  RunRequest request;
  request.command = forward_at_max_speed(spec);
  request.initial = perturbed_start(spec.dim, 7, 0.01);
  request.duration_s = 20;
  const std::string first = telemetry_bytes(spec, request);
  const std::string second = telemetry_bytes(spec, request);
  EXPECT_GT(first.size(), 100000u);
  EXPECT_TRUE(first == second) << "telemetry differs between identical runs";
}

}  // namespace
}  // namespace hopsim
