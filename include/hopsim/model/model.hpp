// The ODE model of a hopper built from its RobotSpec: a body box and, per
// hip, a leg capsule on a hinge (2D) or universal joint (3D) and a slider
// capsule on a prismatic joint. The only piece that touches ODE: its world,
// space, geoms and contacts stay inside model.cpp, and what leaves is plain
// data (Sensors, poses, the bodies by name and role).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hopsim/core/signals.hpp"
#include "hopsim/model/model_bodies.hpp"
#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/terrain/terrain.hpp"

namespace hopsim {

struct InitialConditions {
  Vec3 body_angular_velocity = Vec3::Zero();  // rad/s, a perturbation of the resting start
  Vec3 position_offset = Vec3::Zero();        // m, shifts the whole robot (only rounding changes)
};

class HopperModel {
 public:
  // terrain: the ground instead of the plane z = 0 (null: the plane); it
  // must outlive the model. The robot starts raised by its ground's height.
  HopperModel(const RobotSpec& spec, const InitialConditions& initial, const Terrain* terrain = nullptr);
  ~HopperModel();
  HopperModel(const HopperModel&) = delete;
  HopperModel& operator=(const HopperModel&) = delete;

  // This step's contacts (they replace any a step not taken left behind), and
  // which feet (and whether the body) touch. collide() and step() throw
  // OdeError when ODE fails; the model must then not be stepped again. A
  // robot ODE refuses to build leaves nothing behind.
  void collide();
  Sensors read_sensors(double time) const;
  void apply(const Command& command);
  // An outside force on the body's centre (N, world frame) for the next step (a push).
  void apply_body_force(const Vec3& force);
  // Integrates one sim.step with this step's contacts, then discards them.
  void step();

  const std::vector<ModelBody>& bodies() const { return bodies_; }
  BodyPoses poses() const;            // in the order of bodies()
  Vec3 body_linear_velocity() const;  // ODE's true velocity (envelope check only)

 private:
  struct Ode;  // the ODE objects
  std::vector<ModelBody> bodies_;
  std::unique_ptr<Ode> ode_;
};

}  // namespace hopsim
