// The monopod's behaviour, judged by window statistics of perturbed
// ensembles: hopping is chaotic beyond ~5 s (SPEC section 2), so no band
// here compares one trajectory with another.
//
// Bands come from measured ensembles (20 runs of 60 s, seeds 1-20, spin
// amplitude 0.01 rad/s; `./monopod --duration 60 --perturb-seed N`): each is
// the measured range widened by about its own width again, so that a real
// change in the laws (which moves these figures by far more) fails while
// rounding-level differences between compilers do not.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ensemble.hpp"
#include "hopsim/run/run.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

using test::Ensemble;

Ensemble run_ensemble(const RobotSpec& spec, int runs, double duration_s, MotionCommand command,
                      double amplitude = 0.01) {
  RunRequest request;
  request.command = command;
  request.duration_s = duration_s;
  return test::run_ensemble(spec, request, runs, amplitude);
}

MotionCommand velocity(double vx, double vy = 0) {
  MotionCommand c;
  c.velocity = {vx, vy};
  return c;
}

TEST(Monopod2D, HopsForwardForAMinuteInEveryPerturbedRun) {
  const Ensemble e = run_ensemble(test::shipped_robot("monopod2d.toml"), 20, 60, velocity(1.2));
  EXPECT_EQ(e.falls, 0);
  // Measured 0.6147-0.6199 m.
  EXPECT_ALL_IN(e, "apex_median_m", 0.609, 0.626);
  // Measured -3.59 to -3.55 deg: it leans back while running forward.
  EXPECT_ALL_IN(e, "pitch_mean_deg", -3.65, -3.50);
  // Measured 3.72-3.76 deg.
  EXPECT_ALL_IN(e, "pitch_rms_deg", 3.68, 3.80);
  // Measured 0.623-0.629 m/s; the literal law runs at about half the 1.2 m/s command.
  EXPECT_ALL_IN(e, "speed_x_mean_mps", 0.617, 0.635);
  // Measured 0.470-0.475 s (median of touchdown intervals, quantised by the 5 ms step).
  EXPECT_ALL_IN(e, "hop_period_median_s", 0.465, 0.480);
  // Planar by symmetry, perturbed in pitch only: no roll at all.
  EXPECT_ALL_IN(e, "roll_max_abs_deg", 0.0, 1e-9);
  EXPECT_GE(e.min("hops"), 120);
}

TEST(Monopod3D, HopsForwardForAMinuteInEveryPerturbedRun) {
  const Ensemble e = run_ensemble(test::shipped_robot("monopod3d.toml"), 20, 60, velocity(1.2));
  EXPECT_EQ(e.falls, 0);
  // Measured 0.6149-0.6198 m.
  EXPECT_ALL_IN(e, "apex_median_m", 0.610, 0.626);
  // Measured 0.6233-0.6267 m/s along x, |v_y| <= 0.0011 m/s, |drift| <= 0.06 m: the
  // laws run in the heading frame, so it goes where it is told while its body
  // yaws freely (nothing servos yaw; measured up to 45 deg after 60 s).
  EXPECT_ALL_IN(e, "speed_x_mean_mps", 0.615, 0.635);
  EXPECT_ALL_IN(e, "speed_y_mean_mps", -0.01, 0.01);
  EXPECT_ALL_IN(e, "drift_y_m", -0.12, 0.12);
  // Measured -3.57 to -3.02 deg pitch, roll RMS <= 1.98 deg: a yawed body
  // leans back partly about its own x axis.
  EXPECT_ALL_IN(e, "pitch_mean_deg", -3.70, -2.80);
  EXPECT_ALL_IN(e, "roll_rms_deg", 0.0, 2.6);
  // Measured 0.47-0.48 s.
  EXPECT_ALL_IN(e, "hop_period_median_s", 0.465, 0.485);
}

TEST(Monopod3D, GoesWhereItIsToldAlongY) {
  // The reference went -y when told +y (its y placement did not negate v_y_des).
  const Ensemble e = run_ensemble(test::shipped_robot("monopod3d.toml"), 5, 20, velocity(0, 1.2));
  EXPECT_EQ(e.falls, 0);
  // Measured 0.623-0.628 m/s along +y (seeds 1-5, 20 s), the same gait as along x
  // turned, and |v_x| <= 0.001 m/s.
  EXPECT_ALL_IN(e, "speed_y_mean_mps", 0.615, 0.635);
  EXPECT_ALL_IN(e, "speed_x_mean_mps", -0.01, 0.01);
  // Told -y, it goes -y (measured -0.628 to -0.623 m/s).
  const Ensemble backward = run_ensemble(test::shipped_robot("monopod3d.toml"), 5, 20, velocity(0, -1.2));
  EXPECT_EQ(backward.falls, 0);
  EXPECT_ALL_IN(backward, "speed_y_mean_mps", -0.635, -0.615);
  EXPECT_ALL_IN(backward, "speed_x_mean_mps", -0.01, 0.01);
}

TEST(Monopod2D, ReferenceSettingsReproduceTheReferenceCode) {
  // World CFM 1e-10 and hard contacts, as the reference: 10-20 s window of 20 s runs.
  // SPEC section 2 gives the reference code's apex ~0.608 m, v_x ~0.643 m/s, period
  // 0.465 s. Measured here (unperturbed): 0.598 m, 0.651 m/s, 0.465 s. Runs that fall
  // (SPEC: 5-25 % within 20 s) are left out of the statistics and counted.
  const RobotSpec spec = test::shipped_robot("monopod2d.toml", {{"world.cfm", "1e-10"}});
  Ensemble e = run_ensemble(spec, 12, 20, velocity(1.2), 1e-9);
  std::vector<Summary> standing;
  for (const auto& s : e.summaries)
    if (s.number("fell") == 0) standing.push_back(s);
  e.summaries = standing;
  ASSERT_GE(e.summaries.size(), 6u) << "too many falls: " << e.falls << "/12";
  EXPECT_NEAR(e.mean("apex_median_m"), 0.603, 0.012);
  EXPECT_NEAR(e.mean("speed_x_mean_mps"), 0.647, 0.012);
  EXPECT_NEAR(e.mean("hop_period_median_s"), 0.465, 0.006);
}

// Thesis 3.2 conclusions as trends over small sweeps (5-run ensemble means, 20 s).
double ensemble_mean(const std::string& key, const std::string& parameter, const std::string& value) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml", {{parameter, value}});
  Ensemble e = run_ensemble(spec, 5, 20, velocity(1.2));
  EXPECT_EQ(e.falls, 0) << parameter << "=" << value;
  return e.mean(key);
}

TEST(ThesisConclusions, StifferSpringHopsHigher) {
  // 1: ks up => higher hops (measured ensemble apex 0.595, 0.616, 0.631 m for ks 1800,
  // 2000, 2200; below ks 1800 perturbed runs start to fall).
  const double low = ensemble_mean("apex_median_m", "controller.ks", "1800");
  const double mid = ensemble_mean("apex_median_m", "controller.ks", "2000");
  const double high = ensemble_mean("apex_median_m", "controller.ks", "2200");
  EXPECT_GT(mid - low, 0.01);
  EXPECT_GT(high - mid, 0.01);
}

TEST(ThesisConclusions, LowerK3TiltsTheBodyBack) {
  // 4: k3 down => pitch down (measured -3.97, -3.60, -3.22 deg for k3 700, 1000, 1300).
  const double low = ensemble_mean("pitch_mean_deg", "controller.k3", "700");
  const double mid = ensemble_mean("pitch_mean_deg", "controller.k3", "1000");
  const double high = ensemble_mean("pitch_mean_deg", "controller.k3", "1300");
  EXPECT_LT(low, mid - 0.15);
  EXPECT_LT(mid, high - 0.15);
}

TEST(ThesisConclusions, LowerK4TiltsTheBodyBack) {
  // 5: k4 down => pitch down (measured -4.04 deg at k4 200, -3.60 at 300).
  const double low = ensemble_mean("pitch_mean_deg", "controller.k4", "200");
  const double mid = ensemble_mean("pitch_mean_deg", "controller.k4", "250");
  const double high = ensemble_mean("pitch_mean_deg", "controller.k4", "300");
  EXPECT_LT(low, mid - 0.1);
  EXPECT_LT(mid, high - 0.1);
}

TEST(ThesisConclusions, HigherK5TiltsTheBodyBack) {
  // 6: k5 up => pitch down (measured -3.60 deg at k5 280, -4.04 at 340).
  const double low = ensemble_mean("pitch_mean_deg", "controller.k5", "280");
  const double mid = ensemble_mean("pitch_mean_deg", "controller.k5", "310");
  const double high = ensemble_mean("pitch_mean_deg", "controller.k5", "340");
  EXPECT_GT(low, mid + 0.1);
  EXPECT_GT(mid, high + 0.1);
}

}  // namespace
}  // namespace hopsim
