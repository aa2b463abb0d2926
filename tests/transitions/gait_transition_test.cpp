// Gait switches on the fly (issue 13 items 2 and 3): each ordered transition
// among trot, pace and bound in 3D, and trot <-> bound in 2D, and into and
// out of the pronk from each of them, in thesis mode and
// in tracking mode at 1.0 m/s; 20 perturbed runs each, the switch at 10 s
// plus a seeded phase of up to 1 s (about three hops), 30 s after it.
// Measured with these runs (README, Gait transitions): see each test.
// After a switch a weak hop lands shorter (controller.landing_clearance,
// 0.025 m): over these rows with 80 seeds each (3680 runs) 1 run fell or
// stalled, against 43 without it, and none with the 3D trot after a bound
// holding its pitch at twice k3 (controller.k3_pitch_after_bound).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "ensemble.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

constexpr int kRuns = 20;
constexpr double kAfterSwitch = 30;  // s: the "0 falls within 30 s after the switch"

// Appends " N" (not " " + to_string: GCC 12 warns a false -Wrestrict on it).
void add_seed(std::string& seeds, int seed) {
  seeds += ' ';
  seeds += std::to_string(seed);
}

// 10 s plus a phase in [0, 1) s from the seed: the same on every platform.
double switch_time(int seed) { return 10 + static_cast<double>((seed * 7919 + 13) % 1000) / 1000; }

// The shipped robot file for a gait, in thesis or tracking mode.
RobotSpec robot(const std::string& file, bool tracking, const std::string& gait) {
  return test::shipped_robot(file, tracking ? std::vector<Override>{{"controller.track", "true"}} : std::vector<Override>{},
                             gait);
}

// Seed `seed`'s run: the program's default command (tracking: 1.0 m/s), perturbed.
RunRequest seeded_request(const RobotSpec& spec, double duration_s, const std::string& gait, bool tracking, int seed) {
  RunRequest request = test::forward_run(spec, duration_s, gait);
  if (tracking) request.command.velocity = {1.0, 0};
  request.initial = perturbed_start(spec.dim, static_cast<std::uint64_t>(seed), 0.01);
  return request;
}

// A command-file entry that only switches the gait.
TimedCommand gait_switch(double at_s, const std::string& gait) {
  TimedCommand change;
  change.at_s = at_s;
  change.sets_command = false;
  change.gait = gait;
  return change;
}

// A run that did not fall but stopped running: its second half's mean speed
// below half the command. A trot after a bound can lose its hop this way
// (its stances shorten until it stands), which no fall test sees.
bool stalled(const Summary& s, const RunRequest& request) {
  return !(s.number("fell") > 0) && s.number("speed_x_mean_mps") < 0.5 * request.command.velocity.x();
}

struct TransitionFigures {
  int falls = 0;
  int never_established = 0;     // runs whose new grouping never held
  double established_max_s = 0;  // the slowest of the others
  std::string fallen;            // the seeds that fell
  int stalls = 0;                // runs that stood still instead (see stalled)
  std::string stalled;
};

TransitionFigures run_transitions(const std::string& file, const std::string& from, const std::string& to,
                                  bool tracking) {
  const RobotSpec spec = robot(file, tracking, from);
  TransitionFigures figures;
  for (int seed = 1; seed <= kRuns; ++seed) {
    RunRequest request = seeded_request(spec, switch_time(seed) + kAfterSwitch, from, tracking, seed);
    request.schedule = {gait_switch(switch_time(seed), to)};
    const Summary s = run_simulation(spec, request).summary;
    const bool fell = s.number("fell") > 0, stopped = !fell && stalled(s, request);
    if (fell) {
      ++figures.falls;
      add_seed(figures.fallen, seed);
    } else if (stopped) {
      ++figures.stalls;
      add_seed(figures.stalled, seed);
    }
    // A switch the pace makes through a trot (Gait::leave_through) is two transitions: judge the last.
    const long count = static_cast<long>(s.number("gait_transitions"));
    EXPECT_GE(count, 1) << "seed " << seed;
    if (count < 1) continue;
    const std::string last = "gait_transition_" + std::to_string(count);
    const double established = s.number(last + "_established_s");
    if (std::isnan(established))
      ++figures.never_established;
    else
      figures.established_max_s = std::max(figures.established_max_s, established);
    // A run that stalled on the way (in the trot a switch passes through) may never get there.
    if (!fell && !stopped) {
      const SummaryValue* end = s.find("gait_end");
      EXPECT_TRUE(end && std::get<std::string>(*end) == to) << "seed " << seed;
    }
  }
  std::printf("%s %s>%s %s: falls %d/%d (seeds%s), stalls %d (seeds%s), never established %d, established within %.3f s\n",
              file.c_str(), from.c_str(), to.c_str(), tracking ? "tracking" : "thesis", figures.falls, kRuns,
              figures.fallen.c_str(), figures.stalls, figures.stalled.c_str(), figures.never_established,
              figures.established_max_s);
  return figures;
}

// The "within 3 strides": a stride is two hops, and the trot hops
// every 0.344 s (median, the 3D default run's summary), so 2.06 s.
constexpr double kThreeStrides = 3 * 2 * 0.344;

// Bands: falls at most as measured (the target is 0: where more
// fell, the README's transitions table says so); the grouping established
// within three strides where it was, else within what was measured (to 0.1 s).
void expect_transitions(const std::string& file, const std::string& from, const std::string& to, bool tracking,
                        int measured_falls, int measured_never, double measured_established_s, int measured_stalls = 0) {
  const TransitionFigures f = run_transitions(file, from, to, tracking);
  EXPECT_LE(f.falls, measured_falls);
  EXPECT_LE(f.stalls, measured_stalls);
  EXPECT_LE(f.never_established, measured_never);
  EXPECT_LE(f.established_max_s, std::max(kThreeStrides, measured_established_s));
}

// From the trot: the new pairs hold from their first stances (0.29 s), and
// no run falls (without the landing clearance one thesis bound fell, seed 6).
TEST(GaitTransition, TrotToPace) {
  expect_transitions("quadruped3d.toml", "trot", "pace", false, 0, 0, 0);
  expect_transitions("quadruped3d.toml", "trot", "pace", true, 0, 0, 0);
}
TEST(GaitTransition, TrotToBound) {
  expect_transitions("quadruped3d.toml", "trot", "bound", false, 0, 0, 0);
  expect_transitions("quadruped3d.toml", "trot", "bound", true, 0, 0, 0);
}
// Out of the pace its side-to-side rocking lands the new pairs a foot at a
// time until it dies: the trot, holding the roll with
// controller.k3_roll_after_pace, holds within 1.2 s (thesis) and 1.8 s
// (tracking; with k3, 4.0 and 2.9 s); the bound, reached through 20
// stances of trot (Gait::leave_through), within 0.5 and 0.3 s after that
// trot, and no run falls (with 12 stances, 1 in 20 each).
TEST(GaitTransition, PaceToTrot) {
  expect_transitions("quadruped3d.toml", "pace", "trot", false, 0, 0, 0);
  expect_transitions("quadruped3d.toml", "pace", "trot", true, 0, 0, 0);
}
TEST(GaitTransition, PaceToBound) {
  expect_transitions("quadruped3d.toml", "pace", "bound", false, 0, 0, 0);
  expect_transitions("quadruped3d.toml", "pace", "bound", true, 0, 0, 0);
}
// Out of the bound: its pitching swing dies within 1.6 s for the trot in
// thesis mode and 1.8 s in tracking mode, the trot holding the pitch with
// twice k3 (with k3: 2.6 and 2.5 s; without the landing clearance either,
// 1.4 and 3.4 s), and within 1.4 and 2.0 s for the pace, where no run
// falls (without the landing clearance 1 of 20 tracking, seed 12).
TEST(GaitTransition, BoundToTrot) {
  expect_transitions("quadruped3d.toml", "bound", "trot", false, 0, 0, 1.6);
  expect_transitions("quadruped3d.toml", "bound", "trot", true, 0, 0, 1.8);
}
TEST(GaitTransition, BoundToPace) {
  expect_transitions("quadruped3d.toml", "bound", "pace", false, 0, 0, 1.4);
  expect_transitions("quadruped3d.toml", "bound", "pace", true, 0, 0, 2.0);
}
// 2D: trot -> bound holds from its first stances, and no run falls (with
// the trot's speed integral carried into the bound, 4 of 20 fell tracking);
// bound -> trot does not fall and holds within 1.3 s (thesis) and 0.6 s
// (tracking), the trot holding the pitch with controller.k3_pitch_after_bound
// (with k3: 3.8 and 3.4 s, and 2 of 20 thesis runs stalled, seeds 4 and 20:
// the trot's hops shrink until a pair stands still). In tracking mode no
// run stalls (without the landing clearance 1 of 20, seed 15: the stiff
// servo drives the first trot stances to 1.8 m/s, then a pair lands from a
// weak hop at its stops and stands).
TEST(GaitTransition, PlanarTrotToBound) {
  expect_transitions("quadruped2d.toml", "trot", "bound", false, 0, 0, 0);
  expect_transitions("quadruped2d.toml", "trot", "bound", true, 0, 0, 0);
}
TEST(GaitTransition, PlanarBoundToTrot) {
  expect_transitions("quadruped2d.toml", "bound", "trot", false, 0, 0, 0);
  expect_transitions("quadruped2d.toml", "bound", "trot", true, 0, 0, 0);
}

// Into and out of the pronk (issue 13 item 3). Out of it every new grouping
// holds within 0.36 s and no run falls. Into it from the trot the pronk
// holds from its first stance (0.28 s); from the pace and the bound it is
// reached through a trot (Gait::enter_through and the pace's
// leave_through) and holds within 0.32 s of that. No run falls or stalls
// (without the landing clearance, 1 stall in the trot in 2D tracking mode,
// seed 15, as in PlanarBoundToTrot above).
TEST(GaitTransition, IntoThePronk) {
  for (const bool tracking : {false, true}) {
    expect_transitions("quadruped3d.toml", "trot", "pronk", tracking, 0, 0, 0);
    expect_transitions("quadruped3d.toml", "pace", "pronk", tracking, 0, 0, 0);
    expect_transitions("quadruped2d.toml", "trot", "pronk", tracking, 0, 0, 0);
  }
  expect_transitions("quadruped3d.toml", "bound", "pronk", false, 0, 0, 0.4);
  expect_transitions("quadruped3d.toml", "bound", "pronk", true, 0, 0, 0.4);
  expect_transitions("quadruped2d.toml", "bound", "pronk", false, 0, 0, 0);
  expect_transitions("quadruped2d.toml", "bound", "pronk", true, 0, 0, 0.3);
}
TEST(GaitTransition, OutOfThePronk) {
  for (const bool tracking : {false, true}) {
    expect_transitions("quadruped3d.toml", "pronk", "trot", tracking, 0, 0, 0);
    expect_transitions("quadruped3d.toml", "pronk", "pace", tracking, 0, 0, 0);
    expect_transitions("quadruped3d.toml", "pronk", "bound", tracking, 0, 0, 0);
    expect_transitions("quadruped2d.toml", "pronk", "trot", tracking, 0, 0, 0);
    expect_transitions("quadruped2d.toml", "pronk", "bound", tracking, 0, 0, 0);
  }
}

// Chains (issue 13 item 2): trot -> pace -> bound -> trot within one
// minute, switches 15 s apart (each at a seeded phase), 70 s runs.
// Falls and stalls together.
int chain_failures(const std::string& file, const std::vector<std::string>& chain, bool tracking) {
  const RobotSpec spec = robot(file, tracking, chain.front());
  int falls = 0, stalls = 0;
  std::string fallen, stalled_seeds;
  for (int seed = 1; seed <= kRuns; ++seed) {
    RunRequest request = seeded_request(spec, 70, chain.front(), tracking, seed);
    for (size_t i = 1; i < chain.size(); ++i)
      request.schedule.push_back(gait_switch(switch_time(seed) + 15.0 * static_cast<double>(i - 1), chain[i]));
    const Summary s = run_simulation(spec, request).summary;
    if (s.number("fell") > 0) {
      ++falls;
      add_seed(fallen, seed);
    } else if (stalled(s, request)) {
      ++stalls;
      add_seed(stalled_seeds, seed);
    } else {
      EXPECT_GE(s.number("gait_transitions"), static_cast<double>(chain.size() - 1)) << "seed " << seed << "\n" << summary_json(s);
      EXPECT_EQ(std::get<std::string>(*s.find("gait_end")), chain.back()) << "seed " << seed;
    }
  }
  std::printf("%s chain %s: falls %d/%d (seeds%s), stalls %d (seeds%s)\n", file.c_str(),
              tracking ? "tracking" : "thesis", falls, kRuns, fallen.c_str(), stalls, stalled_seeds.c_str());
  return falls + stalls;
}

// Measured falls + stalls: none (with k3 in the 3D trot after the bound,
// 1 fall tracking, seed 8: that trot lands its pairs a foot at a time,
// pitched 10 degrees, and spins about yaw). Without the landing clearance
// 3D 0 and 0, 2D 1 fall (thesis, seed 10) and 1 stall (tracking); earlier,
// with 12 stances of trot after the pace and k3 in it, 3D 0 and 2; with k3
// in the 2D trot after the bound, 1 and 2 stalls; 6 falls and 1 stall when
// the speed loop's integral carried over a switch. The target is 0.
TEST(GaitTransition, ChainsOfThreeSwitches) {
  EXPECT_LE(chain_failures("quadruped3d.toml", {"trot", "pace", "bound", "trot"}, false), 0);
  EXPECT_LE(chain_failures("quadruped3d.toml", {"trot", "pace", "bound", "trot"}, true), 0);
  EXPECT_LE(chain_failures("quadruped2d.toml", {"trot", "bound", "trot", "bound"}, false), 0);
  EXPECT_LE(chain_failures("quadruped2d.toml", {"trot", "bound", "trot", "bound"}, true), 0);
}

// Chains through the pronk, switches 15 s apart. Measured falls + stalls:
// none (with k3 in the 2D trot after the bound, 1 stall tracking). With the speed loop's
// integral carried over each switch, 2 (3D) and 3 falls + 1 stall (2D)
// fell in tracking mode 0.7-1.4 s after the pronk took over from the trot
// that follows 15 s of bound.
TEST(GaitTransition, ChainsThroughThePronk) {
  EXPECT_LE(chain_failures("quadruped3d.toml", {"trot", "pronk", "bound", "pronk"}, false), 0);
  EXPECT_LE(chain_failures("quadruped3d.toml", {"trot", "pronk", "bound", "pronk"}, true), 0);
  EXPECT_LE(chain_failures("quadruped3d.toml", {"pronk", "pace", "pronk", "trot"}, false), 0);
  EXPECT_LE(chain_failures("quadruped3d.toml", {"pronk", "pace", "pronk", "trot"}, true), 0);
  EXPECT_LE(chain_failures("quadruped2d.toml", {"trot", "pronk", "bound", "pronk"}, false), 0);
  EXPECT_LE(chain_failures("quadruped2d.toml", {"trot", "pronk", "bound", "pronk"}, true), 0);
}

}  // namespace
}  // namespace hopsim
