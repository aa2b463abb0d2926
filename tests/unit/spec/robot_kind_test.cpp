// The loader reads a kind's row, not a list of robots it knows: a kind it
// has never seen loads from the schema's key groups alone.
#include "hopsim/spec/robot_kind.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/spec/robot_spec.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

// Kinds no program runs. A tripod: the biped's keys, three hips, 3D only; a
// one-legged hopper with gaits.
const std::vector<RobotKind> kTripod = {
    {"tripod", {3}, 3, KeyGroup::Common | KeyGroup::AlternatingLegs | KeyGroup::BipedLegs, {}},
    {"hopper", {2}, 1, KeyGroup::Common | KeyGroup::Monopod, {"in place", "forward"}},
};

std::string tripod_file(const std::string& hips, int dim = 3) {
  std::ifstream in(test::robot_path("biped.toml"));
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
  };
  replace("kind = \"biped\"", "kind = \"tripod\"");
  replace("dim = 2 ", "dim = " + std::to_string(dim) + " ");
  replace("positions = [[0.0, 0.0], [0.0, 0.0]]", "positions = " + hips);
  return s;
}

std::string error_of(const std::string& text, const std::string& gait = {}) {
  try {
    parse_robot_spec(text, "tripod.toml", kTripod, {}, gait);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(RobotKind, ALoaderTakesAKindItWasHandedWithTheKeysOfItsGroups) {
  const RobotSpec spec = parse_robot_spec(tripod_file("[[0.1, 0.0], [-0.1, 0.1], [-0.1, -0.1]]"), "tripod.toml", kTripod);
  EXPECT_EQ(spec.kind, "tripod");
  EXPECT_EQ(spec.leg_count(), 3);
  EXPECT_EQ(spec.dim, 3);
  EXPECT_EQ(spec.slider.middle_stop, 0.05);  // an AlternatingLegs key
  EXPECT_TRUE(spec.gait.empty());
}

TEST(RobotKind, ItsLegCountDimsGroupsAndGaitsAreWhatTheLoaderChecks) {
  EXPECT_EQ(error_of(tripod_file("[[0.0, 0.0], [0.0, 0.0]]")), "tripod.toml: hips.positions: a tripod has 3 hips, got 2");
  EXPECT_EQ(error_of(tripod_file("[[0.1, 0.0], [-0.1, 0.1], [-0.1, -0.1]]", 2)),
            "tripod.toml: robot.dim: the tripod must be 3, got 2");
  EXPECT_NE(error_of(tripod_file("[[0.1, 0.0], [-0.1, 0.1], [-0.1, -0.1]]").replace(0, 0, "[extra]\nx = 1\n")).find(
                "unknown key for a tripod"),
            std::string::npos);
  EXPECT_EQ(error_of(tripod_file("[[0.1, 0.0], [-0.1, 0.1], [-0.1, -0.1]]"), "trot"),
            "tripod.toml: gait \"trot\": only a hopper has gaits");
  std::string other = tripod_file("[[0.1, 0.0], [-0.1, 0.1], [-0.1, -0.1]]");
  other.replace(other.find("kind = \"tripod\""), 15, "kind = \"biped\" ");
  EXPECT_EQ(error_of(other), "tripod.toml: robot.kind: must be one of \"tripod\", \"hopper\", got \"biped\"");
}

TEST(RobotKind, FindsKindsAndNamesThemAndTheirGaits) {
  EXPECT_EQ(find_kind(kTripod, "hopper"), &kTripod[1]);
  EXPECT_EQ(find_kind(kTripod, "biped"), nullptr);
  EXPECT_EQ(quoted_kind_names(kTripod), "\"tripod\", \"hopper\"");
  EXPECT_EQ(quoted_kind_names(kTripod, "|"), "\"tripod\"|\"hopper\"");
  EXPECT_EQ(kinds_with_gaits(kTripod), "hopper");
  EXPECT_EQ(kinds_with_gaits(RobotKinds(kTripod).first(1)), "none");
  EXPECT_NO_THROW(check_gait(kTripod[1], "forward"));
  try {
    check_gait(kTripod[1], "trot");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "gait \"trot\": unknown (known gaits: in place, forward)");
  }
  EXPECT_TRUE(holds(kTripod[0].key_groups, KeyGroup::AlternatingLegs));
  EXPECT_FALSE(holds(kTripod[0].key_groups, KeyGroup::Monopod));
}

}  // namespace
}  // namespace hopsim
