#include "hopsim/spec/gait.hpp"

#include "hopsim/core/errors.hpp"

namespace hopsim {

void validate_gait(const Gait& gait, int leg_count) {
  const std::string where = "gait \"" + gait.name + "\": ";
  if (gait.groups.empty()) throw InputError(where + "no groups of legs (virtual legs)");
  std::vector<int> group_of(static_cast<size_t>(leg_count), -1);
  for (size_t g = 0; g < gait.groups.size(); ++g) {
    const std::string group = "group " + std::to_string(g);
    if (gait.groups[g].empty()) throw InputError(where + group + " is empty");
    for (int leg : gait.groups[g]) {
      if (leg < 0 || leg >= leg_count)
        throw InputError(where + group + ": leg " + std::to_string(leg) + " is not one of the robot's legs 0.." +
                         std::to_string(leg_count - 1));
      if (group_of[leg] >= 0)
        throw InputError(where + "leg " + std::to_string(leg) + " is in group " + std::to_string(group_of[leg]) +
                         " and in " + group + " (each leg in exactly one group)");
      group_of[leg] = static_cast<int>(g);
    }
  }
  for (int leg = 0; leg < leg_count; ++leg)
    if (group_of[leg] < 0) throw InputError(where + "leg " + std::to_string(leg) + " is in no group");
  std::vector<int> named(gait.groups.size(), 0);
  for (int g : gait.stance_order) {
    if (g < 0 || g >= static_cast<int>(gait.groups.size()))
      throw InputError(where + "stance order names group " + std::to_string(g) + ", not one of groups 0.." +
                       std::to_string(gait.groups.size() - 1));
    if (named[g]++) throw InputError(where + "stance order names group " + std::to_string(g) + " twice");
  }
  for (size_t g = 0; g < named.size(); ++g)
    if (!named[g]) throw InputError(where + "stance order does not name group " + std::to_string(g));
}

void check_gait_dimension(const Gait& gait, int dim) {
  if (dim == 2 && gait.rocking_axis == Gait::RockingAxis::Roll)
    throw InputError("gait \"" + gait.name +
                     "\": in 2D every hip lies on y = 0, so it is the same as --gait trot; use trot");
}

namespace {
// A pace rocks side to side (+-13 deg of roll at 95 deg/s): the pairs of a
// bound, each with a foot on either side, then land one foot at a time. Its
// switches to the bound pass through this many stances of trot, whose
// diagonal pairs damp the rocking (within 4 stances) and then settle the
// trot the bound starts from: with 12 stances, 12 of 320 runs through the
// pace fell (README, Gait transitions), with 20, 3.
constexpr int kPaceLeaveThroughTrot = 20;
constexpr int kPronkEnterThroughTrot = 8;
}  // namespace

const std::vector<Gait>& gaits() {
  // Thesis 5.2 pairs, SPEC legs 1..4 at hips (-,-), (+,-), (-,+), (+,+).
  // Bound centres its feet (without, 2D bound falls 6/10 within 9 s, running
  // nowhere). Pace centres them too (without, 20/20 fall) and cancels its
  // side pair's thrust moment (without, 3/20 fall); bound needs no such
  // feed-forward (its pitch swing is the gait).
  static const std::vector<Gait> table = {
      {"trot", {{0, 3}, {1, 2}}, {0, 1}, Gait::RockingAxis::Diagonal, false, false},
      {"pace", {{0, 1}, {2, 3}}, {0, 1}, Gait::RockingAxis::Roll, true, true, "trot", kPaceLeaveThroughTrot},
      {"bound", {{0, 2}, {1, 3}}, {0, 1}, Gait::RockingAxis::Pitch, true, false},
      // Every leg as one virtual leg: no rocking, and the group's centre is
      // the body's. Entered through a trot, whose diagonal pairs damp the
      // bound's pitching before every foot lands at once.
      {"pronk", {{0, 1, 2, 3}}, {0}, Gait::RockingAxis::None, false, false, "", 0, "trot", kPronkEnterThroughTrot},
  };
  return table;
}

std::vector<std::string> gait_names() {
  std::vector<std::string> names;
  for (const Gait& g : gaits()) names.push_back(g.name);
  return names;
}

const Gait& gait_named(const std::string& name) {
  for (const Gait& g : gaits())
    if (g.name == name) return g;
  std::string known;
  for (const Gait& g : gaits()) known += (known.empty() ? "" : ", ") + g.name;
  throw InputError("gait \"" + name + "\": unknown (known gaits: " + known + ")");
}

int gait_index(const std::string& name) {
  const std::vector<Gait>& table = gaits();
  for (size_t i = 0; i < table.size(); ++i)
    if (table[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string describe_groups(const Gait& gait) {
  std::string text;
  for (const std::vector<int>& group : gait.groups) {
    if (!text.empty()) text += " / ";
    for (size_t i = 0; i < group.size(); ++i) {
      if (i) text += '+';
      text += std::to_string(group[i] + 1);
    }
  }
  return text;
}

std::vector<std::vector<int>> virtual_leg_groups(const std::string& gait, int leg_count) {
  if (!gait.empty()) {
    const Gait& g = gait_named(gait);
    validate_gait(g, leg_count);
    return g.groups;
  }
  std::vector<std::vector<int>> alone;
  for (int leg = 0; leg < leg_count; ++leg) alone.push_back({leg});
  return alone;
}

}  // namespace hopsim
