// Gaits as data (thesis 5.2, SPEC section 5): a grouping of a robot's legs
// into virtual legs (the legs of one group stand together, as one leg), the
// order in which the groups stand, and the gait's own control choices.
#pragma once

#include <string>
#include <vector>

namespace hopsim {

struct Gait {
  std::string name;
  // The virtual legs: each a group of leg indices (0-based: SPEC's leg 1 is
  // index 0), of any size from one leg to all of them.
  std::vector<std::vector<int>> groups;
  // The order the groups stand in, one cycle, as indices into groups; the
  // first stands first.
  std::vector<int> stance_order;
  // The body axis an alternating stance rocks it about: bound pitches (y),
  // pace rolls (x), trot rocks about the diagonals; the pronk, every foot
  // standing together, rocks about none. A planar robot cannot roll, so its
  // controller refuses a gait that rocks about x.
  enum class RockingAxis { Diagonal, Roll, Pitch, None };
  RockingAxis rocking_axis = RockingAxis::Diagonal;
  // Foot centring: a group whose hips sit off the body centre places its feet
  // relative to the body centre instead of its own hip centre (a trot pair's
  // centre is the body's, so there it changes nothing).
  bool centre_feet = false;
  // Thrust-moment feed-forward: a standing leg of an off-centre group adds
  // the hip torque that points its push through the centre of mass.
  bool cancel_thrust_moment = false;
  // A switch from this gait to another passes through this gait first, for
  // so many of its stances (empty: switches go straight to the new gait).
  std::string leave_through = {};
  int leave_through_stances = 0;
  // A switch into this gait from any gait but this one passes through it
  // first, for so many of its stances (empty: switches come straight in).
  std::string enter_through = {};
  int enter_through_stances = 0;
};

// Throws InputError (naming the gait) unless the gait groups exactly the legs
// 0 .. leg_count-1: every group non-empty, each leg in exactly one group, and
// the stance order naming each group exactly once.
void validate_gait(const Gait& gait, int leg_count);

// Throws InputError (naming the gait) when a robot of this dim cannot run
// it: in 2D every hip lies on y = 0, so a gait rocking about x (the pace)
// groups a front and a rear leg on one line, as the trot does.
void check_gait_dimension(const Gait& gait, int dim);

// The quadruped's gaits, default (trot) first.
const std::vector<Gait>& gaits();
std::vector<std::string> gait_names();
// Throws InputError naming the known gaits when there is no such gait.
const Gait& gait_named(const std::string& name);
// The gait's index in gaits() (telemetry's gait column), -1 for none of them.
int gait_index(const std::string& name);

// The groups in SPEC's leg numbers (from 1), as help text shows them: "1+4 / 2+3".
std::string describe_groups(const Gait& gait);

// The virtual legs a robot's estimate tracks: its gait's groups, or, for a
// robot without gaits (spec gait empty: the monopod, the biped), each leg alone.
std::vector<std::vector<int>> virtual_leg_groups(const std::string& gait, int leg_count);

}  // namespace hopsim
