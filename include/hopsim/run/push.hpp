// Pushes (issue 14 item 1): a force on the body's centre, in the world frame,
// held for a while: --push AT_S,FX,FY,FZ,DURATION_S, or push = { force_n =
// [fx, fy, fz], duration_s = d } in a command file's entry. Pushes that
// overlap add up.
#pragma once

#include <string>
#include <vector>

#include "hopsim/core/geometry.hpp"

namespace hopsim {

struct Push {
  double at_s = 0;                // s, when it starts
  Vec3 force = Vec3::Zero();      // N, world frame, on the body's centre
  double duration_s = 0;          // s
};

inline constexpr double kMaxPushForce = 1e5;  // N per component: far beyond any hopper, short of ODE's overflow
inline constexpr double kMaxPushDuration = 1e3;  // s

// The total force of the pushes acting in the step that starts at step *
// step_s: a push acts in the steps from the one whose time reaches at_s to
// the last before at_s + duration_s (to half a step, as command entries start).
Vec3 push_force_at(const std::vector<Push>& pushes, long step, double step_s);

// "AT_S,FX,FY,FZ,DURATION_S" as the option gives it; throws InputError
// naming the option and what is allowed. In 2D, FY must be 0 (the robot
// moves in the x-z plane).
Push parse_push_option(const std::string& text, int dim);

// A push's values checked as parse_push_option checks them; `where` names
// the key in messages. Throws InputError.
void check_push(const Push& push, int dim, const std::string& where);

}  // namespace hopsim
