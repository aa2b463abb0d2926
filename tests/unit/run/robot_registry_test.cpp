// The robot registry: every row complete, and consistent with the shipped
// robot files and the built programs; its factory and lookups.
#include "hopsim/run/robot_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "ensemble.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/run/simulation.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

TEST(RobotRegistry, EveryRowIsComplete) {
  std::set<std::string> names;
  for (const RobotEntry& row : robot_registry()) {
    const RobotKind& kind = row.kind;
    EXPECT_TRUE(names.insert(kind.name).second) << "twice: " << kind.name;
    EXPECT_FALSE(row.description.empty()) << kind.name;
    ASSERT_FALSE(kind.dims.empty()) << kind.name;
    for (int dim : kind.dims) EXPECT_TRUE(dim == 2 || dim == 3) << kind.name;
    // The step's structs hold kMaxLegs legs: a robot with more needs it raised.
    EXPECT_GE(kind.leg_count, 1) << kind.name;
    EXPECT_LE(kind.leg_count, kMaxLegs) << kind.name;
    EXPECT_TRUE(holds(kind.key_groups, KeyGroup::Common)) << kind.name;
    EXPECT_EQ(row.robot_files.size(), kind.dims.size()) << kind.name << ": a robot file per dimension";
    EXPECT_EQ(row.gait_note.empty(), kind.gaits.empty()) << kind.name << ": gaits are described in --help";
    EXPECT_NE(row.make_controller, nullptr) << kind.name;
    EXPECT_NE(row.scene, nullptr) << kind.name;
  }
  ASSERT_EQ(robot_kinds().size(), robot_registry().size());
  for (size_t i = 0; i < robot_kinds().size(); ++i) EXPECT_EQ(robot_kinds()[i].name, robot_registry()[i].kind.name);
}

TEST(RobotRegistry, EachRowsRobotFilesLoadAsThatKindDimensionAndLegCount) {
  for (const RobotEntry& row : robot_registry()) {
    const std::vector<std::string> gaits = row.kind.gaits.empty() ? std::vector<std::string>{""} : row.kind.gaits;
    for (size_t i = 0; i < row.kind.dims.size(); ++i) {
      const int dim = row.kind.dims[i];
      EXPECT_EQ(&default_robot_file(row, dim), &row.robot_files[i]);
      for (const std::string& gait : gaits) {
        const RobotSpec spec = test::shipped_robot(row.robot_files[i], {}, gait);
        EXPECT_EQ(spec.kind, row.kind.name) << row.robot_files[i];
        EXPECT_EQ(spec.dim, dim) << row.robot_files[i];
        EXPECT_EQ(spec.leg_count(), row.kind.leg_count) << row.robot_files[i];
        EXPECT_EQ(spec.gait, gait) << row.robot_files[i];
      }
    }
  }
}

TEST(RobotRegistry, EveryShippedRobotFileIsARowsFileAndEveryRowHasItsProgram) {
  std::set<std::string> listed;
  for (const RobotEntry& row : robot_registry()) {
    listed.insert(row.robot_files.begin(), row.robot_files.end());
    // src/apps builds one program per robot.kind found in robots/*.toml.
    EXPECT_TRUE(fs::exists(test::program(row.kind.name))) << row.kind.name;
  }
  std::set<std::string> shipped;
  for (const auto& entry : fs::directory_iterator(std::string(HOPSIM_SOURCE_DIR) + "/robots"))
    if (entry.path().extension() == ".toml") shipped.insert(entry.path().filename().string());
  EXPECT_EQ(shipped, listed);
}

TEST(RobotRegistry, EachFactoryMakesAControllerThatHopsItsRobot) {
  for (const RobotEntry& row : robot_registry()) {
    const RobotSpec spec = test::shipped_robot(row.robot_files.front());
    Simulation sim(spec, test::forward_at_max_speed(spec));
    for (int n = 0; n < 400 && sim.step(); ++n) {
    }
    EXPECT_FALSE(sim.fall().fell) << row.kind.name << ": " << sim.fall().reason;
    EXPECT_EQ(sim.steps(), 400) << row.kind.name;
    EXPECT_GT(sim.estimate().position[0], spec.body.position[0]) << row.kind.name << " runs forward";
  }
}

TEST(RobotRegistry, UnknownNamesAndDimensionsAreErrorsThatListWhatThereIs) {
  try {
    registered_robot("hexapod");
    FAIL() << "no error";
  } catch (const InputError& e) {
    // Named by the rows, so a new robot's row leaves this test alone.
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("robot \"hexapod\": not registered (robots: \"", 0), 0u) << message;
    for (const RobotEntry& row : robot_registry())
      EXPECT_NE(message.find("\"" + row.kind.name + "\""), std::string::npos) << message;
  }
  try {
    default_robot_file(registered_robot("biped"), 3);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "the biped has no 3D robot file (dims: 2)");
  }
}

TEST(RobotRegistry, AControllerRunsOnlyTheGaitItsSpecWasLoadedFor) {
  // The spec holds one gait's [gait.<name>.*] values: running another gait
  // with it would silently use the wrong gains.
  const RobotSpec trot = test::shipped_robot("quadruped3d.toml");
  EXPECT_EQ(trot.gait, "trot");
  EXPECT_NO_THROW(make_controller(trot, MotionCommand{}, ""));
  EXPECT_NO_THROW(make_controller(trot, MotionCommand{}, "trot"));
  try {
    make_controller(trot, MotionCommand{}, "pace");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("loaded for gait \"trot\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hopsim
