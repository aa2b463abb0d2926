#include "hopsim/run/telemetry.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/run/command_statistics.hpp"
#include "hopsim/spec/gait.hpp"

namespace hopsim {

namespace {

void add(std::vector<TelemetryColumn>& columns, std::string name, std::string unit, std::string meaning,
         std::function<double(const StepView&)> value) {
  columns.push_back({std::move(name), std::move(unit), std::move(meaning), std::move(value)});
}

const char* kPoseFields[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};

}  // namespace

std::vector<std::string> pose_column_names(int leg_count) {
  std::vector<std::string> names;
  for (const ModelBody& body : model_bodies(leg_count))
    for (const char* field : kPoseFields) names.push_back(body.name + "_" + field);
  return names;
}

std::vector<TelemetryColumn> telemetry_columns(int leg_count) {
  std::vector<TelemetryColumn> c;
  add(c, "t", "s", "simulated time", [](const StepView& v) { return v.estimate.time; });
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    add(c, std::string("body_v") + axes[a], "m/s", "body velocity (filtered)",
        [a](const StepView& v) { return v.estimate.velocity[a]; });
  }
  for (int a = 0; a < 3; ++a) {
    add(c, std::string("body_a") + axes[a], "m/s^2", "body acceleration (filtered)",
        [a](const StepView& v) { return v.estimate.acceleration[a]; });
  }
  add(c, "roll", "rad", "body roll", [](const StepView& v) { return v.estimate.angles.roll; });
  add(c, "pitch", "rad", "body pitch", [](const StepView& v) { return v.estimate.angles.pitch; });
  add(c, "yaw", "rad", "body yaw (unwrapped)", [](const StepView& v) { return v.estimate.angles.yaw; });
  const char* rate_names[3] = {"roll_rate", "pitch_rate", "yaw_rate"};
  for (int a = 0; a < 3; ++a)
    add(c, rate_names[a], "rad/s", "body angle rate (filtered)",
        [a](const StepView& v) { return v.estimate.angle_rates[a]; });
  for (int a = 0; a < 2; ++a) {
    add(c, std::string("v_des_") + axes[a], "m/s", "desired velocity",
        [a](const StepView& v) { return v.trace.velocity_desired[a]; });
    add(c, std::string("p_des_") + axes[a], "m", "desired contact position (flight)",
        [a](const StepView& v) { return v.trace.foot_placement[a]; });
  }
  for (int a = 0; a < 3; ++a)
    add(c, std::string("push_f") + axes[a], "N", "outside force on the body's centre (a push; world frame)",
        [a](const StepView& v) { return v.push_force[a]; });
  add(c, "leg_state", "", "leg-state machine state (1-4; 0 for the monopod)",
      [](const StepView& v) { return static_cast<double>(v.trace.leg_state); });
  std::string gait_meaning = "the gait in force (";
  for (size_t g = 0; g < gaits().size(); ++g)
    gait_meaning += std::to_string(g) + " " + gaits()[g].name + ", ";
  gait_meaning += "-1 for a robot without gaits)";
  add(c, "gait", "", gait_meaning, [](const StepView& v) { return static_cast<double>(v.trace.gait); });
  add(c, "heading_des", "rad", "the command's heading (the quadruped's body turns to it)",
      [](const StepView& v) { return v.trace.heading_desired; });
  add(c, "speed_des", "m/s", "desired speed |v_des|", [](const StepView& v) { return v.trace.velocity_desired.norm(); });
  add(c, "speed_error", "m/s", "body velocity minus v_des along v_des (positive: too fast)", [](const StepView& v) {
    return speed_error_along(v.estimate.velocity.head<2>(), v.trace.velocity_desired, v.trace.heading_desired);
  });
  add(c, "waypoint", "", "index of the waypoint a path runs to (from 0; -1 without a path or once on its last point)",
      [](const StepView& v) { return static_cast<double>(v.trace.waypoint); });
  add(c, "cross_track", "m", "distance off the path's segment, left positive (0 without a path)",
      [](const StepView& v) { return v.trace.cross_track; });
  for (int i = 0; i < leg_count; ++i) {
    std::string leg = "leg" + std::to_string(i + 1);
    std::string slider = "slider" + std::to_string(i + 1);
    std::string foot = "foot" + std::to_string(i + 1);
    const char* hip_axes[2] = {"y", "x"};
    for (int a = 0; a < 2; ++a) {
      std::string suffix = hip_axes[a];
      add(c, leg + "_angle_" + suffix, "rad", "hip angle about " + suffix,
          [i, a](const StepView& v) { return v.estimate.legs[i].hip_angle[a]; });
      add(c, leg + "_rate_" + suffix, "rad/s", "hip rate about " + suffix + " (filtered)",
          [i, a](const StepView& v) { return v.estimate.legs[i].hip_rate[a]; });
      add(c, leg + "_angle_des_" + suffix, "rad", "desired hip angle about " + suffix,
          [i, a](const StepView& v) { return v.trace.legs[i].hip_angle_desired[a]; });
      add(c, leg + "_torque_" + suffix, "N m", "hip torque about " + suffix,
          [i, a](const StepView& v) { return v.command.legs[i].hip_torque[a]; });
    }
    add(c, slider + "_position", "m", "slider position (positive: longer leg)",
        [i](const StepView& v) { return v.estimate.legs[i].slider_position; });
    add(c, slider + "_velocity", "m/s", "slider velocity (filtered)",
        [i](const StepView& v) { return v.estimate.legs[i].slider_velocity; });
    add(c, slider + "_force", "N", "slider force", [i](const StepView& v) { return v.command.legs[i].slider_force; });
    add(c, slider + "_lower_stop", "m", "slider lower stop",
        [i](const StepView& v) { return v.command.legs[i].slider_lower_stop; });
    add(c, foot + "_contact_raw", "0/1", "foot has a contact point this step",
        [i](const StepView& v) { return v.estimate.legs[i].raw_contact ? 1.0 : 0.0; });
    add(c, foot + "_contact_filtered", "0..1", "low-passed contact flag",
        [i](const StepView& v) { return v.estimate.legs[i].contact_filtered; });
    add(c, foot + "_ground", "0/1", "phase from the filtered flag (1 = GROUND)",
        [i](const StepView& v) { return v.estimate.legs[i].phase == Phase::Ground ? 1.0 : 0.0; });
    add(c, foot + "_ground_time", "s", "measured length of the last stance (Tg)",
        [i](const StepView& v) { return v.estimate.legs[i].ground_time; });
  }
  std::vector<std::string> pose_names = pose_column_names(leg_count);
  for (size_t k = 0; k < pose_names.size(); ++k) {
    int body = static_cast<int>(k / 7), field = static_cast<int>(k % 7);
    add(c, pose_names[k], field < 3 ? "m" : "", field < 3 ? "body position" : "orientation quaternion",
        [body, field](const StepView& v) {
          const Pose& p = v.poses.poses[body];
          return field < 3 ? p.position[field] : quaternion_component_wxyz(p.orientation, field - 3);
        });
  }
  return c;
}

TelemetryWriter::TelemetryWriter(std::FILE* out, int leg_count)
    : out_(out), columns_(telemetry_columns(leg_count)) {
  std::string header;
  for (size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i].name;
  header += "\n";
  std::fputs(header.c_str(), out_);
  row_.reserve(columns_.size() * 24);
}

void TelemetryWriter::on_step(const Simulation& sim) {
  const BodyPoses poses = sim.poses();
  const StepView view{sim.sensors(), sim.estimate(), sim.command(), sim.trace(), poses, sim.push_force()};
  row_.clear();
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (i) row_ += ',';
    append_shortest_decimal(row_, columns_[i].value(view));
  }
  row_ += '\n';
  std::fwrite(row_.data(), 1, row_.size(), out_);
}

TelemetryLog read_telemetry_log(const std::string& path, int leg_count) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path + ": is a directory, not a telemetry log");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open telemetry log");
  TelemetryLog log;
  parse_telemetry_log(in, path, leg_count, [&](double t, const BodyPoses& poses) {
    log.times.push_back(t);
    log.poses.push_back(poses);
  });
  return log;
}

long parse_telemetry_log(std::istream& in, const std::string& path, int leg_count,
                         const std::function<void(double, const BodyPoses&)>& on_row) {
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty telemetry log (expected a CSV header)");
  std::vector<std::string> header;
  {
    std::stringstream fields(line);
    std::string name;
    while (std::getline(fields, name, ',')) header.push_back(name);
  }
  std::vector<std::string> wanted = pose_column_names(leg_count);
  const int body_count = static_cast<int>(wanted.size() / 7);
  wanted.insert(wanted.begin(), "t");
  std::vector<int> index;
  for (const auto& name : wanted) {
    int found = -1;
    for (size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) found = static_cast<int>(k);
    if (found < 0)
      throw InputError(path + ":1: column '" + name + "' missing (a log written by --csv for this robot is expected)");
    index.push_back(found);
  }
  long rows = 0;
  double last_time = 0;
  std::vector<double> values(header.size());
  for (long line_number = 2; std::getline(in, line); ++line_number) {
    if (line.empty()) continue;
    const char* p = line.data();
    const char* end = p + line.size();
    for (size_t k = 0; k < header.size(); ++k) {
      auto [next, ec] = std::from_chars(p, end, values[k]);
      if (ec != std::errc() || !std::isfinite(values[k]) || (next != end && *next != ',') ||
          (k + 1 < header.size() && next == end) || (k + 1 == header.size() && next != end))
        throw InputError(path + ":" + std::to_string(line_number) + ": column " + std::to_string(k + 1) + " (" +
                         header[k] + "): expected " + std::to_string(header.size()) +
                         " finite numbers separated by commas");
      p = next + (next != end ? 1 : 0);
    }
    double t = values[index[0]];
    if (rows > 0 && !(t > last_time))
      throw InputError(path + ":" + std::to_string(line_number) + ": time t must increase from row to row");
    BodyPoses poses;
    poses.count = body_count;
    for (int b = 0; b < poses.count; ++b) {
      for (int f = 0; f < 3; ++f) poses.poses[b].position[f] = values[index[1 + 7 * b + f]];
      double wxyz[4];
      for (int f = 0; f < 4; ++f) wxyz[f] = values[index[1 + 7 * b + 3 + f]];
      poses.poses[b].orientation = quaternion_from_wxyz(wxyz);
    }
    on_row(t, poses);
    last_time = t;
    ++rows;
  }
  if (rows == 0) throw InputError(path + ": telemetry log has a header but no rows");
  return rows;
}

}  // namespace hopsim
