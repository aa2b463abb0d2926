// The ODE model of a hopper built from its RobotSpec: a body box and, per
// hip, a leg capsule on a hinge (2D) or universal joint (3D) and a slider
// capsule on a prismatic joint. The only piece that touches ODE.
#pragma once

#include <ode/ode.h>

#include <array>
#include <string>
#include <vector>

#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/core/signals.hpp"

namespace hopsim {

struct InitialConditions {
  Vec3 body_angular_velocity = Vec3::Zero();  // rad/s, a perturbation of the resting start
  Vec3 position_offset = Vec3::Zero();        // m, shifts the whole robot (only rounding changes)
};

// Poses of the robot's bodies in a fixed order: body, then leg i and slider i
// for each hip. Telemetry logs them; the scene is drawn from them.
struct BodyPoses {
  int count = 0;
  std::array<Pose, 1 + 2 * kMaxLegs> poses{};
};

class HopperModel {
 public:
  HopperModel(const RobotSpec& spec, const InitialConditions& initial);
  ~HopperModel();
  HopperModel(const HopperModel&) = delete;
  HopperModel& operator=(const HopperModel&) = delete;

  // Fills the contact group and records which feet (and whether the body) touch.
  // collide() and step() throw OdeError when ODE fails; the model must then not be stepped again.
  void collide();
  Sensors read_sensors(double time) const;
  void apply(const Command& command);
  // dWorldStep, then empties the contact group.
  void step();

  BodyPoses poses() const;
  Vec3 body_linear_velocity() const;  // ODE's true velocity (envelope check only)

  dWorldID world() const { return world_; }
  dSpaceID space() const { return space_; }
  dJointGroupID contact_group() const { return contacts_; }

 private:
  struct Leg {
    dBodyID leg = nullptr, slider = nullptr;
    dGeomID leg_geom = nullptr, slider_geom = nullptr;
    dJointID hip = nullptr, prismatic = nullptr;
    double lower_stop = 0;
  };
  static void near_callback(void* self, dGeomID a, dGeomID b);
  void handle_pair(dGeomID a, dGeomID b);
  void build(const InitialConditions& initial);
  void destroy();

  const RobotSpec& spec_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dGeomID ground_ = nullptr;
  dBodyID body_ = nullptr;
  dGeomID body_geom_ = nullptr;
  std::vector<Leg> legs_;
  std::array<bool, kMaxLegs> foot_contact_{};
  bool body_contact_ = false;
  std::vector<dContactGeom> contact_buffer_;
  std::string collide_error_;  // an OdeError met inside dSpaceCollide, thrown once it returns
};

}  // namespace hopsim
