// A controller turns the estimate and the motion command into a Command
// (actuation, which the model applies) and a ControllerTrace (its targets and
// states, which observers read). The laws it uses are pure; what a controller
// keeps between steps (a leg state, say) is its own, per run.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hopsim/control/foothold_planner.hpp"
#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/core/signals.hpp"

namespace hopsim {

// What the robot is asked to do: run at a velocity, go to a point (the
// thesis's position servo), or run a path of waypoints (3D).
struct MotionCommand {
  enum class Mode { Velocity, Target, Path };
  Mode mode = Mode::Velocity;
  Vec2 velocity = Vec2::Zero();  // m/s, (x, y), limited to the robot's max speed
  Vec2 target = Vec2::Zero();    // m, (x, y) world position
  // Path: through these points (m, world) in order at path_speed, stopping
  // on the last (control/command_guidance.hpp).
  std::vector<Vec2> waypoints;
  double path_speed = 0;  // m/s
  // 3D, velocity mode: the frame the velocity is given in turns, heading(t) =
  // heading + turn_rate t from the world's x axis (x along the heading), and
  // the quadruped's stance yaw servo turns the body to it. 0 and 0: the world.
  // The frame follows at most controller.turn_rate_limit_deg_s.
  double heading = 0;    // rad
  double turn_rate = 0;  // rad/s

  // Tracking mode for this command; unset: the robot file's controller.track
  // (the window's t key sets it during a run).
  std::optional<bool> track;

  double heading_at(double time) const { return heading + turn_rate * time; }

  // v_des per axis (SPEC section 2), in the command's own frame (the heading's;
  // a target's is the world's).
  Vec2 desired_velocity(const Vec3& body_position, double max_speed) const;
};

// Extra named counts a controller adds to the run summary (e.g. stances per leg).
using SummaryCounts = std::vector<std::pair<std::string, long>>;

// One step's decision: both parts start zeroed, so what a controller leaves
// unset is 0.
struct ControllerOutput {
  Command command;
  ControllerTrace trace;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerOutput update(const Estimate& estimate) = 0;
  // A new command from the next update on (a command schedule's entry).
  virtual void set_command(const MotionCommand& command) = 0;
  virtual SummaryCounts summary_counts() const { return {}; }

  // Gaits (the quadruped): a switch to the named gait, made when the gait in
  // force next allows it (regroup). Throws InputError naming the gait when
  // this robot cannot switch to it during a run; the default has no gaits.
  virtual void request_gait(const std::string& gait);
  // Terrain-aware placement: from the next flight on, the robot chooses its
  // speeds so that its feet land clear of the map's forbidden spans
  // (foothold_guide.hpp). Throws InputError when this robot cannot; the default cannot.
  virtual void plan_footholds(const FootholdMap& map);
  // Called before each update: the groups of legs the estimator must track
  // as virtual legs from this step on, when the controller regroups them now
  // (a gait switch); nothing otherwise.
  virtual std::optional<std::vector<std::vector<int>>> regroup(const Estimate&) { return std::nullopt; }
};

// Each kind's controller comes from its robot registry row (run/robot_registry.hpp: make_controller).

}  // namespace hopsim
