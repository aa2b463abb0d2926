// Terrain-aware placement (issue 14 item 5, in part): the biped told the
// terrain (--plan-footholds) against the same runs blind, 20 perturbed runs
// each in tracking mode. The target (0 falls, no foot in a gap) is
// not met; these bands hold what was measured, so that a change to the
// planner shows what it is worth.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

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

Figures run_biped(const std::string& terrain_file, double speed, bool plan) {
  const RobotSpec spec = test::shipped_robot("biped.toml", {{"controller.track", "true"}});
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
  std::printf("biped %g m/s on %s %s: falls %d/%d, runs with a foot in a gap %d\n", speed, terrain_file.c_str(),
              plan ? "planned" : "blind", figures.falls, kRuns, figures.runs_in_gaps);
  return figures;
}

// 0.3 m gaps every metre at 1.5 m/s, where two steps span a metre: planned,
// 5 of 20 fall, each with a foot dropped into a gap (4 counted before a foot
// in a gap was a fall: seed 10's was thrown out by the gap's wall); blind, 11,
// all so. Bands: as measured.
TEST(FootholdPlanning, BipedOverGapsFallsLessThanBlind) {
  const Figures planned = run_biped("gaps_30cm.toml", 1.5, true);
  const Figures blind = run_biped("gaps_30cm.toml", 1.5, false);
  EXPECT_LE(planned.falls, 5);
  EXPECT_LE(planned.runs_in_gaps, 5);
  EXPECT_LT(planned.falls, blind.falls) << "what the planner is worth";
}

}  // namespace
}  // namespace hopsim
