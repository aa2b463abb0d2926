// Terrain-aware placement (issue 14 item 5, in part): the biped told the
// terrain (--plan-footholds) against the same runs blind, 20 perturbed runs
// each in tracking mode. Over the gaps at 1.5 m/s it meets the issue's
// target (0 falls, no foot in a gap) in these runs; at other speeds and on
// the stairs it does not (README, Terrain-aware placement).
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

struct Figures {
  int falls = 0;
  int runs_in_gaps = 0;  // runs with a foot in a gap: a touchdown there, or one that dropped in
};

Figures run_biped(const std::string& terrain_file, double speed, bool plan, std::vector<Override> overrides = {}) {
  overrides.push_back({"controller.track", "true"});
  const RobotSpec spec = test::shipped_robot("biped.toml", overrides);
  RunRequest request;
  request.command.velocity = {speed, 0};
  request.duration_s = 23.0 / speed + 3;  // 20 m past the terrain's start at 3 m
  request.terrain = std::make_shared<const Terrain>(
      load_terrain(std::string(HOPSIM_SOURCE_DIR) + "/robots/terrain/" + terrain_file), spec.dim);
  request.plan_footholds = plan;
  const test::Ensemble ensemble = test::run_ensemble(spec, request, kRuns);
  Figures figures{ensemble.falls, 0};
  for (const Summary& s : ensemble.summaries) {
    // A foot that drops into a gap ends the run before it touches down there.
    const bool dropped_in = s.text("fall_reason").rfind("a foot fell into a gap", 0) == 0;
    if (s.number("touchdowns_in_gaps") > 0 || dropped_in) ++figures.runs_in_gaps;
  }
  std::printf("biped %g m/s on %s %s%s: falls %d/%d, runs with a foot in a gap %d\n", speed, terrain_file.c_str(),
              plan ? "planned" : "blind", overrides.size() > 1 ? " (with --set)" : "", figures.falls, kRuns,
              figures.runs_in_gaps);
  return figures;
}

// 0.3 m gaps every metre at 1.5 m/s, where two steps span a metre. Planned
// with its speed and each stance's push (the next flight's length), 0 of
// these 20 fall (4 of 100 over seeds 1-100); with its speed alone
// (foothold_push_down and _up 0) 5 fall (35 of 100), each with a foot dropped
// into a gap; blind, 11, all so. Bands: the planner at most 2, since 20 runs
// at 4 % have 2 falls or fewer 95 % of the time; the push against speed alone
// (its worth) and both against blind.
TEST(FootholdPlanning, BipedOverGapsLandsClearWithItsSpeedAndPush) {
  const Figures planned = run_biped("gaps_30cm.toml", 1.5, true);
  const Figures speed_only = run_biped("gaps_30cm.toml", 1.5, true,
                                       {{"controller.foothold_push_down", "0"}, {"controller.foothold_push_up", "0"}});
  const Figures blind = run_biped("gaps_30cm.toml", 1.5, false);
  EXPECT_LE(planned.falls, 2);
  EXPECT_LE(planned.runs_in_gaps, 2);
  EXPECT_GE(speed_only.falls, planned.falls + 3) << "what the push is worth";
  EXPECT_LT(speed_only.falls, blind.falls) << "what planning the speed is worth";
}

}  // namespace
}  // namespace hopsim
