#include "hopsim/control/controller.hpp"

#include "hopsim/control/biped_controller.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/control/monopod_controller.hpp"
#include "hopsim/control/quadruped_controller.hpp"
#include "hopsim/control/raibert_laws.hpp"

namespace hopsim {

Vec2 MotionCommand::desired_velocity(const Vec3& body_position, double max_speed) const {
  if (mode == Mode::Target)
    return {desired_velocity_toward(target[0], body_position[0], max_speed),
            desired_velocity_toward(target[1], body_position[1], max_speed)};
  return {limit_speed(velocity[0], max_speed), limit_speed(velocity[1], max_speed)};
}

std::unique_ptr<Controller> make_controller(const RobotSpec& spec, const MotionCommand& command,
                                            const std::string& gait) {
  switch (spec.kind) {
    case RobotKind::Monopod: return std::make_unique<MonopodController>(spec, command);
    case RobotKind::Biped: return std::make_unique<BipedController>(spec, command);
    case RobotKind::Quadruped:
      // The spec holds one gait's values ([gait.<name>.*]): run that gait.
      if (!gait.empty() && gait != spec.gait)
        throw InputError(spec.source + ": loaded for gait \"" + spec.gait + "\", asked to run \"" + gait +
                         "\" (load the robot file for the gait it runs)");
      return std::make_unique<QuadrupedController>(spec, command, gait_named(spec.gait));
    default: break;
  }
  throw InputError(spec.source + ": robot.kind: no controller for a " + to_string(spec.kind) + " yet");
}

}  // namespace hopsim
