// Where a motion command points the robot each step (issue 12 items 3 and 4):
// the command's frame (its heading) and the velocity asked in that frame.
// The heading turns toward the command's at most controller.turn_rate_limit_deg_s:
// told to face 90 degrees at once, the pace and the bound fell in 3 and 4 of 10
// runs. A path of waypoints becomes a velocity along the segment the robot
// is on, steered back onto it and braked before corners and the last
// waypoint, where the robot stays and hops in place.
#pragma once

#include <vector>

#include "hopsim/control/controller.hpp"

namespace hopsim {

// The heading moved toward `target` by at most max_change (rad); unwrapped,
// so a command of 270 degrees turns 270 degrees.
double turn_toward(double heading, double target, double max_change);

// The angle equal to `angle` modulo 2 pi nearest to `reference`.
double nearest_equivalent_angle(double angle, double reference);

// Speed through a corner that turns by `turn_angle` (rad): the whole speed
// straight on, none at a right angle or sharper.
double corner_speed(double speed, double turn_angle);

struct PathGains {
  double cross_track_gain = 0;  // 1/s
  double deceleration = 0;      // m/s^2
};

struct PathVelocity {
  Vec2 velocity = Vec2::Zero();  // m/s, world frame
  double cross_track = 0;        // m, signed distance from the segment's line (left positive)
  bool passed = false;           // the robot is past the segment's end (never for the last one)
};

// The velocity on the segment from -> to at `position`: along it at `speed`,
// braked to exit_speed at its end (a middle waypoint) or to rest on `to`
// (last: then toward the point itself), plus cross_track_gain times the
// distance off the line back toward it. The speed along the segment (the
// last: toward its point) is at most along_limit.
PathVelocity path_velocity(const Vec2& from, const Vec2& to, const Vec2& position, double speed, double exit_speed,
                           bool last, const PathGains& gains, double along_limit);

// One step's frame and velocity.
struct CommandFrame {
  double heading = 0;            // rad, from the world's x axis
  double turn_rate = 0;          // rad/s, of the heading this step
  Vec2 velocity = Vec2::Zero();  // m/s, in the frame (x along the heading), within the speed limit
  // Paths only:
  bool on_path = false;    // the command is a path (of any number of points)
  int waypoint = -1;       // index of the waypoint run to; -1 without a path or on its end
  double cross_track = 0;  // m

  // The frame is not the thesis's world frame: it is turned, turning or
  // follows a path (the quadruped's yaw servo then uses its steering gains).
  bool steers() const { return heading != 0 || turn_rate != 0 || on_path; }
};

// A run's guidance: the heading as it turns and the progress along a path.
class CommandGuidance {
 public:
  CommandGuidance(const ControllerSpec& gains, double step);
  // New turning and path gains (a gait switch), keeping the heading and path progress.
  void set_gains(const ControllerSpec& gains);
  CommandFrame update(const MotionCommand& command, const Vec3& position, double time, double speed_limit);

 private:
  double max_turn_;  // rad per step
  PathGains path_gains_;
  double step_;
  double heading_ = 0;  // rad, as it turns; from the world's x axis, which every robot starts facing
  std::vector<Vec2> waypoints_;      // the path being followed (a new list starts it again)
  size_t next_ = 0;                  // index of the waypoint run to
  bool arrived_ = false;             // on the last waypoint: hopping in place
  Vec2 segment_start_ = Vec2::Zero();  // m, where the path began (the first segment's start)
};

}  // namespace hopsim
