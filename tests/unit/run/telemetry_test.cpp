#include "hopsim/run/telemetry.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <sstream>
#include <string>

#include "hopsim/core/errors.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

// `steps` steps of the shipped robot's telemetry, as the file --csv writes.
std::string telemetry_text(const RobotSpec& spec, int steps) {
  const std::string path = testing::TempDir() + "/hopsim_telemetry_text.csv";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  EXPECT_NE(file, nullptr);
  Simulation sim(spec, test::forward(1.2));
  {
    TelemetryWriter writer(file, spec.leg_count());
    for (int n = 0; n < steps; ++n) sim.step(&writer);
  }
  std::fclose(file);
  std::FILE* in = std::fopen(path.c_str(), "rb");
  std::string text;
  char buffer[65536];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, in)) > 0;) text.append(buffer, n);
  std::fclose(in);
  std::remove(path.c_str());
  return text;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

TEST(Telemetry, TheHeaderIsTheColumnTableInOrderWithUniqueNames) {
  for (const char* file : {"monopod2d.toml", "biped.toml", "quadruped3d.toml"}) {
    const RobotSpec spec = test::shipped_robot(file);
    const std::vector<TelemetryColumn> columns = telemetry_columns(spec.leg_count());
    std::string header;
    std::set<std::string> names;
    for (const TelemetryColumn& column : columns) {
      header += (header.empty() ? "" : ",") + column.name;
      EXPECT_TRUE(names.insert(column.name).second) << file << ": " << column.name << " twice";
      EXPECT_FALSE(column.meaning.empty()) << column.name;
    }
    EXPECT_EQ(first_line(telemetry_text(spec, 1)), header) << file;
  }
}

TEST(Telemetry, EveryBodyHasItsSevenPoseColumns) {
  for (int legs : {1, 2, 4}) {
    const std::vector<std::string> names = pose_column_names(legs);
    // The body, then a leg and a slider per leg (model_bodies), x y z qw qx qy qz each.
    EXPECT_EQ(names.size(), static_cast<size_t>(7 * (1 + 2 * legs))) << legs << " legs";
  }
}

TEST(Telemetry, LogReadsBackThePosesExactly) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  const std::string path = testing::TempDir() + "/hopsim_log.csv";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  Simulation sim(spec, test::forward(1.2));
  BodyPoses last_seen;
  {
    TelemetryWriter writer(file, spec.leg_count());
    for (int n = 0; n < 300; ++n) {
      last_seen = sim.poses();  // what the writer sees: the poses before the step
      sim.step(&writer);
    }
  }
  std::fclose(file);
  const TelemetryLog log = read_telemetry_log(path, spec.leg_count());
  std::remove(path.c_str());
  ASSERT_EQ(log.times.size(), 300u);
  EXPECT_DOUBLE_EQ(log.times.back(), 299 * spec.sim.step);
  ASSERT_EQ(log.poses.back().count, 3);
  // Shortest round-trip formatting: every value comes back bit for bit.
  for (int b = 0; b < 3; ++b) {
    EXPECT_EQ(log.poses.back().poses[b].position, last_seen.poses[b].position) << "body " << b;
    EXPECT_EQ(log.poses.back().poses[b].orientation.coeffs(), last_seen.poses[b].orientation.coeffs()) << "body " << b;
  }
}

// The parse error for `log` read as a monopod's, or "" when it parses.
std::string parse_error(const std::string& log) {
  std::istringstream in(log);
  try {
    parse_telemetry_log(in, "run.csv", 1, [](double, const BodyPoses&) {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Telemetry, AMalformedLogIsRefusedNamingTheFileLineAndColumn) {
  const std::string text = telemetry_text(test::shipped_robot("monopod2d.toml"), 3);
  const std::string header = first_line(text);
  const std::string row = text.substr(header.size() + 1, text.find('\n', header.size() + 1) - header.size() - 1);
  ASSERT_EQ(parse_error(text), "");

  EXPECT_NE(parse_error("").find("run.csv: empty telemetry log"), std::string::npos);
  EXPECT_NE(parse_error(header + "\n").find("run.csv: telemetry log has a header but no rows"), std::string::npos);
  EXPECT_NE(parse_error("t,x\n0,0\n").find("run.csv:1: column 'body_x' missing"), std::string::npos)
      << parse_error("t,x\n0,0\n");
  // A word where the second column's number should be.
  const std::string bad_number = row.substr(0, row.find(',') + 1) + "fast" + row.substr(row.find(',', row.find(',') + 1));
  EXPECT_NE(parse_error(header + "\n" + row + "\n" + bad_number + "\n").find("run.csv:3: column 2 ("),
            std::string::npos);
  EXPECT_NE(parse_error(header + "\n" + row + "\n" + row.substr(0, row.rfind(',')) + "\n").find("run.csv:3: column"),
            std::string::npos)
      << "a short row";
  EXPECT_NE(parse_error(header + "\n" + row + "\n" + row + "\n").find("run.csv:3: time t must increase"),
            std::string::npos);
}

}  // namespace
}  // namespace hopsim
