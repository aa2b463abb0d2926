// Telemetry: one table of columns drives the CSV header, each row, the
// column documentation and the replay parser.
#pragma once

#include <cstdio>
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "hopsim/model/model.hpp"
#include "hopsim/run/simulation.hpp"

namespace hopsim {

struct StepView {
  const Sensors& sensors;
  const Estimate& estimate;
  const Command& command;
  const ControllerTrace& trace;
  const BodyPoses& poses;
  const Vec3& push_force;  // N, world frame
};

struct TelemetryColumn {
  std::string name;
  std::string unit;
  std::string meaning;
  std::function<double(const StepView&)> value;
};

std::vector<TelemetryColumn> telemetry_columns(int leg_count);

// The pose columns (x, y, z, qw, qx, qy, qz) of each of the model's bodies, by its name, in BodyPoses order.
std::vector<std::string> pose_column_names(int leg_count);

// Writes rows to a stream the caller owns; values in shortest round-trip form.
class TelemetryWriter final : public StepObserver {
 public:
  TelemetryWriter(std::FILE* out, int leg_count);
  void on_step(const Simulation& sim) override;

 private:
  std::FILE* out_;
  std::vector<TelemetryColumn> columns_;
  std::string row_;
};

// What replay needs from a log: the time and every body's pose per row (whole log in memory: tests).
struct TelemetryLog {
  std::vector<double> times;
  std::vector<BodyPoses> poses;
};

// Throws InputError naming the file, line and column on anything malformed.
TelemetryLog read_telemetry_log(const std::string& path, int leg_count);
// Streams the rows to on_row (replay holds one row at a time); returns the row count.
long parse_telemetry_log(std::istream& in, const std::string& source_name, int leg_count,
                         const std::function<void(double time, const BodyPoses& poses)>& on_row);

}  // namespace hopsim
