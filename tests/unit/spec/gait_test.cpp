// The gait table (thesis 5.2, SPEC section 5): groups of legs, their stance
// order, and the validation every grouping passes, for the quadruped's gaits
// and for groupings other gaits and robots need (one group of four, single legs).
#include "hopsim/spec/gait.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hopsim/core/errors.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

using Groups = std::vector<std::vector<int>>;

// The InputError validate_gait throws, or "" when it throws none.
std::string validation_error(const Gait& gait, int leg_count) {
  try {
    validate_gait(gait, leg_count);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Gaits, GroupTheLegsAsThesisSection52) {
  // SPEC legs 1..4 are indices 0..3; the first group stands first.
  EXPECT_EQ(gait_named("trot").groups, (Groups{{0, 3}, {1, 2}}));
  EXPECT_EQ(gait_named("pace").groups, (Groups{{0, 1}, {2, 3}}));
  EXPECT_EQ(gait_named("bound").groups, (Groups{{0, 2}, {1, 3}}));
  for (const std::string name : {"trot", "pace", "bound"})
    EXPECT_EQ(gait_named(name).stance_order, (std::vector<int>{0, 1})) << name;
  // The pronk: every leg in one group, standing alone in its cycle.
  EXPECT_EQ(gait_named("pronk").groups, (Groups{{0, 1, 2, 3}}));
  EXPECT_EQ(gait_named("pronk").stance_order, (std::vector<int>{0}));
  EXPECT_EQ(gait_names().front(), "trot");  // the executable's default
}

TEST(Gaits, EachTableRowIsAValidGroupingOfTheQuadrupedsLegs) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  for (const Gait& gait : gaits()) EXPECT_EQ(validation_error(gait, spec.leg_count()), "") << gait.name;
}

TEST(Gaits, GroupTheRightHips) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  for (const Gait& gait : gaits()) {
    if (gait.name == "pronk") continue;  // one group of all four (GroupTheLegsAsThesisSection52)
    for (const auto& group : gait.groups) {
      ASSERT_EQ(group.size(), 2u) << gait.name;
      const Vec2 a = spec.hips[group[0]], b = spec.hips[group[1]];
      const bool same_side = a.y() == b.y(), same_end = a.x() == b.x();
      if (gait.name == "trot") { EXPECT_TRUE(!same_side && !same_end) << "diagonals"; }
      if (gait.name == "pace") { EXPECT_TRUE(same_side && !same_end) << "one side"; }
      if (gait.name == "bound") { EXPECT_TRUE(!same_side && same_end) << "one end"; }
    }
  }
  EXPECT_EQ(gait_named("pace").rocking_axis, Gait::RockingAxis::Roll);
  EXPECT_EQ(gait_named("bound").rocking_axis, Gait::RockingAxis::Pitch);
  EXPECT_EQ(gait_named("pronk").rocking_axis, Gait::RockingAxis::None);
}

TEST(Gaits, DescribeTheirGroupsInSpecLegNumbers) {
  EXPECT_EQ(describe_groups(gait_named("trot")), "1+4 / 2+3");
  EXPECT_EQ(describe_groups({"pronk", {{0, 1, 2, 3}}, {0}}), "1+2+3+4");
  EXPECT_EQ(describe_groups({"biped", {{0}, {1}}, {0, 1}}), "1 / 2");
}

TEST(Gaits, UnknownNameIsAnInputErrorNamingTheKnownOnes) {
  try {
    gait_named("gallop");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trot, pace, bound"), std::string::npos) << e.what();
  }
}

TEST(GaitValidation, AllFourLegsAsOneVirtualLegIsAGait) {
  // The pronk: one group of every leg, standing alone in its cycle.
  const Gait pronk{"pronk", {{0, 1, 2, 3}}, {0}, Gait::RockingAxis::Pitch, false, false};
  EXPECT_EQ(validation_error(pronk, 4), "");
}

TEST(GaitValidation, GroupsOfOneLegAndOfUnequalSizesAreGaits) {
  // The biped's two legs alternating; four single legs in a walk's order; one leg and three.
  EXPECT_EQ(validation_error({"biped", {{0}, {1}}, {0, 1}}, 2), "");
  EXPECT_EQ(validation_error({"walk", {{0}, {1}, {2}, {3}}, {0, 3, 1, 2}}, 4), "");
  EXPECT_EQ(validation_error({"one and three", {{2}, {0, 1, 3}}, {1, 0}}, 4), "");
}

TEST(GaitValidation, EveryLegInExactlyOneNonEmptyGroup) {
  struct Case {
    Gait gait;
    const char* message;
  };
  const std::vector<Case> cases = {
      {{"none", {}, {}}, "gait \"none\": no groups"},
      {{"hole", {{0, 1}, {}, {2, 3}}, {0, 1, 2}}, "gait \"hole\": group 1 is empty"},
      {{"twice", {{0, 1}, {1, 2, 3}}, {0, 1}}, "gait \"twice\": leg 1 is in group 0 and in group 1"},
      {{"short", {{0, 3}, {1}}, {0, 1}}, "gait \"short\": leg 2 is in no group"},
      {{"fifth", {{0, 3}, {1, 2, 4}}, {0, 1}}, "gait \"fifth\": group 1: leg 4 is not one of the robot's legs 0..3"},
      {{"negative", {{-1, 0, 1, 2, 3}}, {0}}, "leg -1 is not one of the robot's legs 0..3"},
  };
  for (const Case& c : cases) {
    const std::string error = validation_error(c.gait, 4);
    EXPECT_NE(error.find(c.message), std::string::npos) << c.gait.name << ": " << error;
  }
}

TEST(GaitValidation, TheStanceOrderNamesEachGroupOnce) {
  const Groups trot = {{0, 3}, {1, 2}};
  EXPECT_EQ(validation_error({"reversed", trot, {1, 0}}, 4), "");
  EXPECT_NE(validation_error({"half", trot, {0}}, 4).find("stance order does not name group 1"), std::string::npos);
  EXPECT_NE(validation_error({"empty", trot, {}}, 4).find("stance order does not name group 0"), std::string::npos);
  EXPECT_NE(validation_error({"again", trot, {0, 1, 0}}, 4).find("names group 0 twice"), std::string::npos);
  EXPECT_NE(validation_error({"third", trot, {0, 1, 2}}, 4).find("names group 2, not one of groups 0..1"),
            std::string::npos);
}

TEST(VirtualLegGroups, AreTheGaitsGroupsOrEachLegAlone) {
  EXPECT_EQ(virtual_leg_groups("bound", 4), gait_named("bound").groups);
  EXPECT_EQ(virtual_leg_groups("", 2), (Groups{{0}, {1}}));  // the biped
  EXPECT_EQ(virtual_leg_groups("", 1), (Groups{{0}}));       // the monopod
  // A gait does not fit a robot with other legs.
  EXPECT_THROW(virtual_leg_groups("trot", 2), InputError);
  EXPECT_THROW(virtual_leg_groups("gallop", 4), InputError);
}

}  // namespace
}  // namespace hopsim
