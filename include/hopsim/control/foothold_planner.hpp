// Terrain-aware foot placement (issue 14 item 5): a robot told where it must
// not step chooses its speed, hop by hop, so that its feet land clear.
// Step length is adjusted by forward speed, the widest of the three means
// Hodgins and Raibert (1991) compared (speed, hop height, stance time): a
// speed change of dv for the next stance moves the next foothold by about
// dv (Ts + Tf) and this one by -k6 dv (eq. 2.1). Pure: no ODE, no run.
#pragma once

#include <memory>
#include <vector>

#include "hopsim/core/height_grid.hpp"

namespace hopsim {

// A stretch along x where no foot may land (m), its edges' margins included.
struct ForbiddenSpan {
  double from_x = 0, to_x = 0;
};

// What the robot is told of the ground ahead.
struct FootholdMap {
  std::vector<ForbiddenSpan> forbidden;      // sorted by from_x, not overlapping
  std::shared_ptr<const HeightGrid> ground;  // heights, for when a foot comes down; none: level at 0

  bool clear(double x) const;
  // m from x to the nearest forbidden span (0 inside one; infinite when there is none).
  double clearance(double x) const;
  double height(double x) const { return ground ? ground->height(x, 0) : 0; }
};

// The forbidden spans `spans` widened by margin on each side, sorted and merged.
std::vector<ForbiddenSpan> widened_spans(std::vector<ForbiddenSpan> spans, double margin);

// How a hop responds to the planner's speed offset dv (m/s, added to the
// velocity the placement aims at): the next stance leaves at desired + dv
// (eq. 2.1 with k6 near deadbeat), this foothold moves by -k6 dv, and each
// later one is predicted at the nominal offset for its speed.
struct HopModel {
  double stance_time = 0;       // s, the last stance's
  double flight_time = 0;       // s, this flight's, liftoff to its predicted touchdown
  double k6 = 0;                // s, eq. 2.1's speed gain
  double offset_per_speed = 0;  // s, d(foot offset)/d(speed) of the placement law: its Tg/2 + k6
  // m, added to each later hop's travel: how far the step-ahead predictions
  // have missed on average (learnt from touchdowns, FootholdGuide).
  double flight_shift = 0;
};

// The flight under way, as predicted at its top.
struct FlightPrediction {
  double touchdown_x = 0;  // m, the centre of mass's x when the foot lands
  double foot_x = 0;       // m, where the foot lands with no offset
  double speed = 0;        // m/s, the centre of mass's, forward: constant in flight
};

struct FootholdPlanLimits {
  double max_offset = 0.3;  // m/s, |dv| for any one hop
  // m/s, most a hop's speed may differ from the last one's when the planner
  // changes it: a larger change is not made in one stance (the 2D monopod
  // at 1.41 m/s, told 0.95, ran 1.58). An offset of 0 is always allowed.
  double max_change = 0.25;
  int choices = 17;         // offsets tried per hop, evenly over [-max, max] (0.05 m/s apart at 0.4)
  int horizon = 4;          // footholds planned ahead, this flight's included (at most kMaxFootholdHorizon)
  // A foothold closer than this to a forbidden span (m) costs as much as a
  // speed offset of 5 (comfort - clearance) (m/s) now, at any depth:
  // predictions err by a few centimetres, so the planner keeps room to spare.
  double comfort = 0.15;
};

inline constexpr int kMaxFootholdHorizon = 8;

// One hop of a plan: where its foot lands and the speed it leaves at.
struct PlannedHop {
  double foot_x = 0;  // m
  double speed = 0;   // m/s
};

struct FootholdPlan {
  double speed_offset = 0;       // m/s, this flight's dv
  int clear_footholds = 0;       // of the horizon, from this flight's on
  std::vector<PlannedHop> hops;  // the horizon's, this flight's first (empty when nothing is forbidden)
};

// The plan for this flight's placement: of the offset sequences over
// the horizon, the one whose footholds stay clear longest, then with the
// smallest cost: the weighted sum of squared offsets and of the footholds'
// shortfalls of comfort (later hops weigh half as much: they are planned
// again). 0 when nothing ahead is forbidden.
FootholdPlan plan_footholds(const FootholdMap& map, const FlightPrediction& flight, double speed_desired,
                            const HopModel& model, const FootholdPlanLimits& limits);

}  // namespace hopsim
