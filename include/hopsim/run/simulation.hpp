// One run: model, estimator, controller, fall detection and clock. A
// per-run object with no shared state, so runs in one process never interfere.
#pragma once

#include <memory>
#include <string>

#include "hopsim/control/controller.hpp"
#include "hopsim/estimate/estimator.hpp"
#include "hopsim/model/model.hpp"
#include "hopsim/spec/robot_spec.hpp"

namespace hopsim {

struct FallInfo {
  bool fell = false;
  double time = 0;     // s
  std::string reason;  // what ended the run, in words
};

class Simulation;

// Throws InputError (naming the terrain file) when the robot's start is not
// on the terrain's ground: outside its extent, or a foot over a gap.
void check_terrain_start(const Terrain& terrain, const RobotSpec& spec);

// Sees each step's state at time t: sensed, estimated, commanded (and the
// controller's trace), poses at t.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const Simulation& sim) = 0;
};

class Simulation {
 public:
  // gait: the quadruped's (trot, pace, bound); empty for the other robots.
  // terrain: the ground (null: the plane z = 0).
  Simulation(const RobotSpec& spec, const MotionCommand& command, const InitialConditions& initial = {},
             const std::string& gait = "", std::shared_ptr<const Terrain> terrain = nullptr);

  // Senses at t, controls, shows the observer the state at t, then integrates
  // to t + step. Returns false (and integrates nothing) once the robot has fallen.
  // An error inside ODE ends the run as a fall whose reason is ODE's message.
  bool step(StepObserver* observer = nullptr);
  // The controller follows this command from the next step on.
  void set_command(const MotionCommand& command) { controller_->set_command(command); }
  // The quadruped switches to this gait when its gait in force next allows
  // (Controller::request_gait; throws InputError for a gait it cannot switch to).
  void request_gait(const std::string& gait) { controller_->request_gait(gait); }
  // The robot is told the terrain and plans its footholds on it
  // (Controller::plan_footholds; InputError on the plane or for a robot that cannot).
  void plan_footholds();
  // An outside force on the body's centre (N, world frame) from the next step
  // on, until changed (a push; zero: none).
  void set_push_force(const Vec3& force) { push_force_ = force; }
  const Vec3& push_force() const { return push_force_; }

  double time() const { return static_cast<double>(steps_) * spec_.sim.step; }  // s
  long steps() const { return steps_; }
  const RobotSpec& spec() const { return spec_; }
  const Sensors& sensors() const { return sensors_; }
  const Estimate& estimate() const { return estimator_.estimate(); }
  const Command& command() const { return output_.command; }
  const ControllerTrace& trace() const { return output_.trace; }
  BodyPoses poses() const { return model_.poses(); }
  const FallInfo& fall() const { return fall_; }
  const Controller& controller() const { return *controller_; }
  const std::vector<ModelBody>& bodies() const { return model_.bodies(); }  // in the order of poses()
  const Terrain* terrain() const { return terrain_.get(); }  // null on the plane

 private:
  bool advance(StepObserver* observer);
  void check_fall(const Estimate& e);
  bool foot_in_gap() const;  // some foot's whole cap is below the rim of a gap it is over

  RobotSpec spec_;
  std::shared_ptr<const Terrain> terrain_;
  HopperModel model_;
  Estimator estimator_;
  std::unique_ptr<Controller> controller_;
  Sensors sensors_;
  ControllerOutput output_;
  FallInfo fall_;
  Vec3 push_force_ = Vec3::Zero();
  long steps_ = 0;
};

}  // namespace hopsim
