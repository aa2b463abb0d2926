// What a robot planning its footholds is told of a terrain: the gaps, and
// every edge where the ground jumps (a step, a riser, a gap's rim), each
// widened by a margin; and the ground's heights.
#pragma once

#include "hopsim/control/foothold_planner.hpp"
#include "hopsim/terrain/terrain.hpp"

namespace hopsim {

// A jump of more than this between neighbouring grid samples (m) is an edge.
inline constexpr double kFootholdEdgeJump = 0.02;

FootholdMap foothold_map(const Terrain& terrain, double margin);

}  // namespace hopsim
