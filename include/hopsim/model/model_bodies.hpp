// The model's bodies by name and role. Each body's role is the robot-file
// section that shapes it (body, leg, slider) and, for a leg's parts, the leg
// it belongs to. The model lists them in the order of its poses, so the
// layout is the model's alone: telemetry names its pose columns, the scene
// draws and studies find the feet through this list.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hopsim/core/geometry.hpp"
#include "hopsim/core/signals.hpp"

namespace hopsim {

enum class BodyRole { Body, Leg, Slider };

struct ModelBody {
  std::string name;  // "body", "leg1", "slider1", ...: telemetry's pose column prefix
  BodyRole role = BodyRole::Body;
  int leg = -1;      // 0-based leg of a leg or slider; -1 for the body
};

// Room for the bodies of the robot with the most legs the step's structs hold.
inline constexpr int kMaxBodies = 1 + 2 * kMaxLegs;

// The bodies a model of a robot with leg_count legs has, in the order of its BodyPoses.
std::vector<ModelBody> model_bodies(int leg_count);

// Where the body with this role (and leg) is in that list; throws std::out_of_range when there is none.
int body_index(const std::vector<ModelBody>& bodies, BodyRole role, int leg = -1);

// Each body's pose at one step, in the order of model_bodies().
struct BodyPoses {
  int count = 0;
  std::array<Pose, kMaxBodies> poses{};
};

}  // namespace hopsim
