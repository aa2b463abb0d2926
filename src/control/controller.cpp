#include "hopsim/control/controller.hpp"

#include "hopsim/control/raibert_laws.hpp"
#include "hopsim/core/errors.hpp"

namespace hopsim {

Vec2 MotionCommand::desired_velocity(const Vec3& body_position, double max_speed) const {
  if (mode == Mode::Target)
    return {desired_velocity_toward(target[0], body_position[0], max_speed),
            desired_velocity_toward(target[1], body_position[1], max_speed)};
  return {limit_speed(velocity[0], max_speed), limit_speed(velocity[1], max_speed)};
}

void Controller::request_gait(const std::string& gait) {
  throw InputError("gait \"" + gait + "\": this robot has no gaits");
}

void Controller::plan_footholds(const FootholdMap&) {
  throw InputError("--plan-footholds: only the planar robots with one flight at a time plan their footholds "
                   "(the 2D monopod and the biped)");
}

}  // namespace hopsim
