// Each kind of bad robot file or --set gives one line naming the file, the
// key and what is allowed.
#include "hopsim/spec/robot_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/run/robot_registry.hpp"  // robot_kinds(): the kinds the programs load
#include "test_support.hpp"

namespace hopsim {
namespace {

std::string shipped_text(const std::string& file = "monopod2d.toml") {
  std::ifstream in(test::robot_path(file));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replaces the first line that starts with `starts_with` (std::regex trips a
// GCC 12 -Wmaybe-uninitialized false positive in the sanitizer build).
std::string replace_line(std::string text, const std::string& starts_with, const std::string& line) {
  size_t begin = 0;
  if (text.rfind(starts_with, 0) != 0) {
    const size_t newline = text.find("\n" + starts_with);
    EXPECT_NE(newline, std::string::npos) << "no line starts with " << starts_with;
    if (newline == std::string::npos) return text;
    begin = newline + 1;
  }
  const size_t end = text.find('\n', begin);
  return text.replace(begin, (end == std::string::npos ? text.size() : end) - begin, line);
}

std::string error_of(const std::string& text, const std::vector<Override>& overrides = {},
                     const std::string& gait = {}) {
  try {
    parse_robot_spec(text, "robot.toml", robot_kinds(), overrides, gait);
  } catch (const InputError& e) {
    std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    return message;
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(RobotSpec, ShippedMonopodsLoadWithTheSpecNumbers) {
  RobotSpec spec = test::shipped_robot("monopod2d.toml");
  EXPECT_EQ(spec.dim, 2);
  EXPECT_EQ(spec.body.mass, 10);
  EXPECT_EQ(spec.leg.mass, 3);
  EXPECT_EQ(spec.slider.mass, 0.7);
  EXPECT_EQ(spec.controller.ks, 2000);
  EXPECT_EQ(spec.controller.k5, 280);
  EXPECT_EQ(spec.sim.step, 0.005);
  EXPECT_DOUBLE_EQ(spec.placement_radius(), 0.47);
  EXPECT_EQ(test::shipped_robot("monopod3d.toml").dim, 3);
}

TEST(RobotSpec, EveryRobotHasTheCanonicalKeys) {
  for (const RobotKind& kind : robot_kinds()) {
    auto keys = robot_keys(kind);
    for (const char* key : {"body.mass", "leg.mass", "slider.mass", "controller.ks", "controller.k1", "controller.k2",
                            "controller.k3", "controller.k4", "controller.k5", "controller.k6",
                            "controller.max_speed", "sim.step"})
      EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << kind.name << " " << key;
  }
}

TEST(RobotSpec, SyntaxErrorNamesFileAndLine) {
  std::string e = error_of(replace_line(shipped_text(), "mass = 10.0", "mass = = 10"));
  EXPECT_NE(e.find("robot.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("syntax error"), std::string::npos) << e;
}

TEST(RobotSpec, UnknownKeyListsTheSectionsKeys) {
  std::string e = error_of(replace_line(shipped_text(), "mass = 10.0", "mass = 10.0\nmas = 3"));
  EXPECT_NE(e.find("robot.toml: body.mas: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("body.mass"), std::string::npos) << e;
}

TEST(RobotSpec, MissingKeyIsNamed) {
  std::string e = error_of(replace_line(shipped_text(), "k4 = ", ""));
  EXPECT_NE(e.find("controller.k4: missing"), std::string::npos) << e;
}

TEST(RobotSpec, DuplicateKeyIsRejected) {
  std::string e = error_of(replace_line(shipped_text(), "k4 = ", "k4 = 300.0\nk4 = 301.0"));
  EXPECT_NE(e.find("robot.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("k4"), std::string::npos) << e;
}

TEST(RobotSpec, WrongTypeSaysWhatIsExpected) {
  std::string e = error_of(replace_line(shipped_text(), "ks = ", "ks = \"stiff\""));
  EXPECT_NE(e.find("controller.ks: must be a number, got a string"), std::string::npos) << e;
  e = error_of(replace_line(shipped_text(), "size = ", "size = [0.8, 0.1]"));
  EXPECT_NE(e.find("body.size: must be an array of 3 numbers"), std::string::npos) << e;
}

TEST(RobotSpec, NonFiniteAndNegativeValuesAreRejected) {
  EXPECT_NE(error_of(replace_line(shipped_text(), "ks = ", "ks = nan")).find("controller.ks: must be >= 0, got nan"),
            std::string::npos);
  EXPECT_NE(error_of(replace_line(shipped_text(), "k1 = ", "k1 = inf")).find("controller.k1"), std::string::npos);
  std::string e = error_of(replace_line(shipped_text(), "mass = 10.0", "mass = -10.0"));
  EXPECT_NE(e.find("body.mass: must be > 0, got -10"), std::string::npos) << e;
  e = error_of(replace_line(shipped_text(), "mass = 10.0", "mass = 0"));
  EXPECT_NE(e.find("body.mass: must be > 0, got 0"), std::string::npos) << e;
}

TEST(RobotSpec, OutOfRangeRelationsAreRejected) {
  std::string e = error_of(replace_line(shipped_text(), "step = ", "step = 0"));
  EXPECT_NE(e.find("sim.step: must be (0, 0.1]"), std::string::npos) << e;
  e = error_of(replace_line(shipped_text(), "lower_stop = ", "lower_stop = 0.2"));
  EXPECT_NE(e.find("slider.lower_stop: must be <= slider.upper_stop (0.17), got 0.2"), std::string::npos) << e;
  e = error_of(replace_line(shipped_text(), "contact_cutoff_hz = ", "contact_cutoff_hz = 200.0"));
  EXPECT_NE(e.find("estimator.contact_cutoff_hz: must be below the Nyquist rate"), std::string::npos) << e;
  e = error_of(replace_line(shipped_text(), "angle_limit_deg = ", "angle_limit_deg = 90"));
  EXPECT_NE(e.find("leg.angle_limit_deg: must be (0, 90)"), std::string::npos) << e;
  e = error_of(replace_line(shipped_text(), "dim = ", "dim = 4"));
  EXPECT_NE(e.find("robot.dim: must be 2 or 3, got 4"), std::string::npos) << e;
}

TEST(RobotSpec, OverridesAreValidatedLikeTheFile) {
  RobotSpec spec =
      parse_robot_spec(shipped_text(), "robot.toml", robot_kinds(), {{"controller.ks", "2600"}, {"body.mass", "20"}});
  EXPECT_EQ(spec.controller.ks, 2600);
  EXPECT_EQ(spec.body.mass, 20);
  std::string e = error_of(shipped_text(), {{"body.mass", "-1"}});
  EXPECT_NE(e.find("--set body.mass=-1"), std::string::npos) << e;
  EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
  e = error_of(shipped_text(), {{"body.mas", "1"}});
  EXPECT_NE(e.find("--set body.mas=1: unknown key"), std::string::npos) << e;
  e = error_of(shipped_text(), {{"controller.ks", "abc"}});
  EXPECT_NE(e.find("--set controller.ks=abc: value is not valid"), std::string::npos) << e;
  e = error_of(shipped_text(), {{"sim.step", "1e9"}});
  EXPECT_NE(e.find("--set sim.step=1e9"), std::string::npos) << e;
  EXPECT_THROW(parse_override("controller.ks"), InputError);
  EXPECT_THROW(parse_override("=3"), InputError);
  Override o = parse_override("render.camera_offset=[1, 2, 3]");
  EXPECT_EQ(o.key, "render.camera_offset");
  EXPECT_EQ(o.value, "[1, 2, 3]");
}

TEST(GaitSections, TheChosenGaitsValuesReplaceTheFilesAndSetStillWins) {
  const RobotSpec trot = test::shipped_robot("quadruped3d.toml");
  EXPECT_EQ(trot.gait, "trot");
  EXPECT_EQ(trot.controller.extension_force, 400);
  EXPECT_TRUE(std::isinf(trot.controller.pitch_torque_limit));
  const RobotSpec pace = test::shipped_robot("quadruped3d.toml", {}, "pace");
  EXPECT_EQ(pace.gait, "pace");
  EXPECT_EQ(pace.controller.extension_force, 150);
  EXPECT_EQ(pace.controller.pitch_torque_limit, 200);
  EXPECT_EQ(pace.controller.ks, trot.controller.ks);  // the rest is the file's
  const RobotSpec set = test::shipped_robot("quadruped3d.toml", {{"controller.extension_force", "300"}}, "pace");
  EXPECT_EQ(set.controller.extension_force, 300);
  EXPECT_EQ(set.controller.pitch_torque_limit, 200);
  // Any section but robot can vary by gait.
  const std::string text = shipped_text("quadruped3d.toml") + "\n[gait.bound.slider]\nmiddle_stop = 0.16\n";
  EXPECT_EQ(parse_robot_spec(text, "robot.toml", robot_kinds(), {}, "bound").slider.middle_stop, 0.16);
  EXPECT_EQ(parse_robot_spec(text, "robot.toml", robot_kinds(), {}, "trot").slider.middle_stop, 0.15);
  // Robots without gaits take none.
  EXPECT_EQ(test::shipped_robot("monopod3d.toml").gait, "");
}

TEST(GaitSections, EachGaitARunMaySwitchToHasItsControllerValues) {
  const RobotSpec trot = test::shipped_robot("quadruped3d.toml", {{"controller.k1", "90"}});
  ASSERT_EQ(trot.gait_controllers.size(), 4u);
  EXPECT_EQ(trot.gait_controllers[0].first, "trot");
  EXPECT_EQ(trot.controller_for_gait("trot")->extension_force, 400);
  EXPECT_EQ(trot.controller_for_gait("pace")->extension_force, 150);
  EXPECT_EQ(trot.controller_for_gait("pace")->pitch_torque_limit, 200);
  EXPECT_EQ(trot.controller_for_gait("bound")->track_max_speed, 1.1);
  EXPECT_EQ(trot.controller_for_gait("pronk")->max_speed, 1.2);
  EXPECT_EQ(trot.controller_for_gait("pronk")->track_max_speed, 1.3);
  for (const auto& [gait, controller] : trot.gait_controllers) EXPECT_EQ(controller.k1, 90) << gait;  // --set wins
  EXPECT_EQ(trot.controller_for_gait("gallop"), nullptr);
  // A planar robot cannot pace; the robots without gaits have none.
  const RobotSpec planar = test::shipped_robot("quadruped2d.toml");
  EXPECT_NE(planar.controller_for_gait("bound"), nullptr);
  EXPECT_EQ(planar.controller_for_gait("pace"), nullptr);
  EXPECT_TRUE(test::shipped_robot("biped.toml").gait_controllers.empty());
  // Only controller values change during a run: a gait table setting another section is no switch.
  const std::string text = shipped_text("quadruped3d.toml") + "\n[gait.bound.slider]\nmiddle_stop = 0.16\n";
  const RobotSpec moved = parse_robot_spec(text, "robot.toml", robot_kinds(), {}, "trot");
  EXPECT_NE(moved.controller_for_gait("pace"), nullptr);
  EXPECT_EQ(moved.controller_for_gait("bound"), nullptr);
  EXPECT_TRUE(parse_robot_spec(text, "robot.toml", robot_kinds(), {}, "bound").gait_controllers.empty());
}

TEST(GaitSections, BadSectionsAreNamedWithTheirGait) {
  const std::string quadruped = shipped_text("quadruped3d.toml");
  auto with = [&](const std::string& section) { return quadruped + "\n" + section + "\n"; };
  EXPECT_EQ(error_of(with("[gait.gallop.controller]\nk1 = 1.0")),
            "robot.toml: gait.gallop: gait \"gallop\": unknown (known gaits: trot, pace, bound, pronk)");
  EXPECT_EQ(error_of(with("[gait.trot.controller]\nbogus = 1.0")).rfind("robot.toml: gait.trot.controller.bogus: unknown key", 0), 0u);
  EXPECT_NE(error_of(with("[gait.trot.robot]\nname = \"x\"")).find("robot.* cannot vary by gait"), std::string::npos);
  // A bad value names the gait even when another gait runs.
  EXPECT_EQ(error_of(with("[gait.bound.leg]\nmass = -1.0"), {}, "trot"),
            "robot.toml: gait.bound: leg.mass: must be > 0, got -1");
  EXPECT_EQ(error_of(with("[gait.pace]\nk1 = 1.0")).rfind("robot.toml: gait.pace.k1: unknown key", 0), 0u);
  EXPECT_EQ(error_of(shipped_text("monopod2d.toml") + "\n[gait.trot.controller]\nk1 = 1.0\n"),
            "robot.toml: gait: only a quadruped's file has gait sections ([gait.<name>.<section>])");
  EXPECT_EQ(error_of(shipped_text("monopod2d.toml"), {}, "trot"), "robot.toml: gait \"trot\": only a quadruped has gaits");
  EXPECT_EQ(error_of(quadruped, {}, "gallop"), "robot.toml: gait \"gallop\": unknown (known gaits: trot, pace, bound, pronk)");
}

TEST(RobotSpec, MissingFileIsNamed) {
  try {
    load_robot_spec("/nonexistent/robot.toml", robot_kinds());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.toml: cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hopsim
