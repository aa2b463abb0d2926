#include "hopsim/spec/gait.hpp"

#include "hopsim/core/errors.hpp"

namespace hopsim {

const std::vector<Gait>& gaits() {
  // Thesis 5.2 pairs, SPEC legs 1..4 at hips (-,-), (+,-), (-,+), (+,+).
  // Bound centres its feet (without, 2D bound falls 6/10 within 9 s, running
  // nowhere). Pace centres them too (without, 20/20 fall) and cancels its
  // side pair's thrust moment (without, 3/20 fall); bound needs no such
  // feed-forward (its pitch swing is the gait).
  static const std::vector<Gait> table = {
      {"trot", {{{0, 3}, {1, 2}}}, Gait::RockingAxis::Diagonal, false, false},
      {"pace", {{{0, 1}, {2, 3}}}, Gait::RockingAxis::Roll, true, true},
      {"bound", {{{0, 2}, {1, 3}}}, Gait::RockingAxis::Pitch, true, false},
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

}  // namespace hopsim
