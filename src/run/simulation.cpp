#include "hopsim/run/simulation.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/model/ode_runtime.hpp"
#include "hopsim/run/foothold_map.hpp"
#include "hopsim/run/robot_registry.hpp"  // make_controller
#include "hopsim/spec/gait.hpp"

namespace hopsim {

namespace {
constexpr double kFallAngle = 45 * std::numbers::pi / 180;
// ODE flings some fallen robots upward at tens of m/s; nothing hopping goes near these.
constexpr double kMaxSpeed = 30;   // m/s
constexpr double kMaxHeight = 20;  // m

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
}  // namespace

void check_terrain_start(const Terrain& terrain, const RobotSpec& spec) {
  const Vec3& centre = spec.body.position;
  if (!terrain.covers(centre[0], centre[1]))
    throw InputError(terrain.spec().source + ": the robot starts at (" + message_decimal(centre[0]) + ", " +
                     message_decimal(centre[1]) + ") m, outside the extent");
  for (const Vec2& hip : spec.hips)
    if (terrain.in_gap(centre[0] + hip[0]))
      throw InputError(terrain.spec().source + ": a gap lies under the robot's start (a foot at x = " +
                       message_decimal(centre[0] + hip[0]) + " m)");
}

Simulation::Simulation(const RobotSpec& spec, const MotionCommand& command, const InitialConditions& initial,
                       const std::string& gait, std::shared_ptr<const Terrain> terrain)
    : spec_(spec),
      terrain_(std::move(terrain)),
      model_(spec_, initial, terrain_.get()),
      estimator_(spec_, virtual_leg_groups(spec_.gait, spec_.leg_count())),
      controller_(make_controller(spec_, command, gait)) {
  if (terrain_) check_terrain_start(*terrain_, spec_);
}

void Simulation::plan_footholds() {
  if (!terrain_) throw InputError("--plan-footholds: give --terrain (the footholds are planned on it)");
  controller_->plan_footholds(foothold_map(*terrain_, spec_.controller.foothold_margin));
}

bool Simulation::step(StepObserver* observer) {
  if (fall_.fell) return false;
  try {
    return advance(observer);
  } catch (const OdeError& e) {
    // ODE cannot go on with this world: the run ends here, as a fall with ODE's words.
    fall_ = {true, time(), e.what()};
    return false;
  }
}

bool Simulation::advance(StepObserver* observer) {
  const double t = time();
  model_.collide();
  sensors_ = model_.read_sensors(t);
  const Estimate& e = estimator_.update(sensors_);
  check_fall(e);
  if (fall_.fell) {
    output_ = ControllerOutput{};
  } else {
    // A gait switch regroups the virtual legs before this step's control.
    if (auto groups = controller_->regroup(e)) estimator_.regroup(*groups);
    output_ = controller_->update(estimator_.estimate());
  }
  if (observer) observer->on_step(*this);
  if (fall_.fell) return false;  // the model discards the step's contacts itself
  model_.apply(output_.command);
  if (push_force_ != Vec3::Zero()) model_.apply_body_force(push_force_);
  model_.step();
  ++steps_;
  return true;
}

bool Simulation::foot_in_gap() const {
  const BodyPoses poses = model_.poses();
  for (int leg = 0; leg < spec_.leg_count(); ++leg) {
    const size_t slider = static_cast<size_t>(body_index(model_.bodies(), BodyRole::Slider, leg));
    const Vec3 tip = spec_.foot_tip(poses.poses[slider]);
    if (terrain_->in_gap(tip[0]) && tip[2] + 2 * spec_.slider.radius < terrain_->surface(tip[0], tip[1])) return true;
  }
  return false;
}

void Simulation::check_fall(const Estimate& e) {
  auto fell = [&](std::string reason) {
    fall_ = {true, e.time, std::move(reason)};
  };
  const Vec3 true_velocity = model_.body_linear_velocity();
  if (!finite(e.position) || !finite(true_velocity) || !std::isfinite(e.angles.roll) ||
      !std::isfinite(e.angles.pitch) || !std::isfinite(e.angles.yaw)) {
    fell("non-finite state");
  } else if (sensors_.body_contact) {
    fell("body touched the ground");
  } else if (std::abs(e.angles.pitch) > kFallAngle) {
    fell("|pitch| above 45 deg");
  } else if (std::abs(e.angles.roll) > kFallAngle) {
    fell("|roll| above 45 deg");
  } else if (terrain_ && !terrain_->covers(e.position[0], e.position[1])) {
    fell("left the terrain's extent (" + terrain_->spec().source + ")");
  } else if (terrain_ && e.position[2] < e.ground_height) {
    fell("fell into a gap (the body below the ground's rim)");
  } else if (terrain_ && !terrain_->spec().gaps.empty() && foot_in_gap()) {
    // Past this the foot meets the gap's wall, where the height field's
    // contacts push straight up: a biped's foot 0.3 m down was thrown out
    // at 20 m/s (seed 10 over gaps_30cm.toml at 1.5 m/s).
    fell("a foot fell into a gap (its whole cap below the ground's rim)");
  } else if (true_velocity[0] * true_velocity[0] + true_velocity[1] * true_velocity[1] +
                     true_velocity[2] * true_velocity[2] >
                 kMaxSpeed * kMaxSpeed ||
             e.position[2] - e.ground_height > kMaxHeight) {
    std::ostringstream reason;
    reason << "left the sane envelope (speed > " << kMaxSpeed << " m/s or height > " << kMaxHeight << " m)";
    fell(reason.str());
  }
}

}  // namespace hopsim
