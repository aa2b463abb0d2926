#include "hopsim/window/window_observer.hpp"

#include <cmath>
#include <numbers>

#include "hopsim/run/robot_registry.hpp"
#include "hopsim/spec/gait.hpp"

namespace hopsim {

RunStatus run_status(const Simulation& sim) {
  RunStatus status;
  const Estimate& estimate = sim.estimate();
  status.time = sim.time();
  status.has_motion = true;
  status.speed = std::hypot(estimate.velocity[0], estimate.velocity[1]);
  const Vec2& command = sim.trace().velocity_desired;
  status.speed_command = std::hypot(command[0], command[1]);
  status.heading = estimate.angles.yaw * 180 / std::numbers::pi;
  // The gait in force (a switch changes it), else the robot's own.
  status.gait = sim.trace().gait >= 0 ? gaits().at(static_cast<size_t>(sim.trace().gait)).name : sim.spec().gait;
  status.tracking = sim.trace().tracking;
  status.fell = sim.fall().fell;
  status.fall_reason = sim.fall().reason;
  return status;
}

WindowObserver::WindowObserver(WindowSession& session, const RobotSpec& spec) : session_(session), spec_(spec) {}

void WindowObserver::on_step(const Simulation& sim) {
  if (verdict_ != WindowVerdict::Continue) return;
  const SceneBuilder scene = registered_robot(spec_.kind).scene;
  verdict_ = session_.offer(
      sim.time(),
      [&] {
        Scene now = scene(spec_, sim.poses(), sim.time());
        if (sim.terrain()) now.ground = sim.terrain()->grid();
        return now;
      },
      run_status(sim));
}

}  // namespace hopsim
