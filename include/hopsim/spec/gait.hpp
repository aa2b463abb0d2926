// The quadruped's gaits as data (thesis 5.2, SPEC section 5): which legs
// pair into each virtual leg, the axis the body rocks about, and the one
// gait-specific choice, whether a pair places its feet about the body centre.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace hopsim {

struct Gait {
  std::string name;
  // Legs (0-based: SPEC's leg 1 is index 0) of virtual leg 0 and virtual leg 1.
  std::array<std::array<int, 2>, 2> pairs{};
  // The body axis an alternating stance rocks it about: bound pitches (y),
  // pace rolls (x), trot rocks about the diagonals. A planar robot cannot
  // roll, so its controller refuses a gait that rocks about x.
  enum class RockingAxis { Diagonal, Roll, Pitch };
  RockingAxis rocking_axis = RockingAxis::Diagonal;
  // Foot centring: a pair whose hips sit off the body centre places its feet
  // relative to the body centre instead of its own hip midpoint (a trot pair's
  // midpoint is the centre, so there it changes nothing).
  bool centre_feet = false;
  // Thrust-moment feed-forward: a standing leg of an off-centre pair adds the
  // hip torque that points its push through the centre of mass.
  bool cancel_thrust_moment = false;
};

// The gaits, default (trot) first.
const std::vector<Gait>& gaits();
std::vector<std::string> gait_names();
// Throws InputError naming the known gaits when there is no such gait.
const Gait& gait_named(const std::string& name);

}  // namespace hopsim
