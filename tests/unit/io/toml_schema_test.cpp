// The TOML-schema helper: ranges, typed reads and unknown keys, each failing
// with one line that names the file (or the --set), the key and what is allowed.
#include "hopsim/io/toml_schema.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hopsim/core/errors.hpp"

namespace hopsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using enum ValueType;

const KeyRule kMass{"body.mass", Number, "kg", "body box mass", positive(), closed(1e-3, 1e4)};

// The message a call throws (an InputError, one line), or "" when it throws none.
template <class Call>
std::string error_of(Call call) {
  try {
    call();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  }
  return "";
}

toml::table parse(const std::string& text) { return parse_toml(text, "t.toml"); }

TEST(Range, BoundsOpenClosedAndInfinite) {
  const Range step{0, 0.1, true, false};
  EXPECT_FALSE(step.contains(0));
  EXPECT_TRUE(step.contains(1e-12));
  EXPECT_TRUE(step.contains(0.1));
  EXPECT_FALSE(step.contains(0.1000001));
  EXPECT_FALSE(step.contains(std::nan("")));
  EXPECT_EQ(step.describe(), "(0, 0.1]");
  EXPECT_FALSE(any_finite().contains(kInf));
  EXPECT_FALSE(any_finite().contains(-kInf));
  EXPECT_EQ(any_finite().describe(), "any finite number");
  const Range friction{0, kInf, false, false, true};
  EXPECT_TRUE(friction.contains(kInf));
  EXPECT_FALSE(friction.contains(-kInf));
  EXPECT_EQ(friction.describe(), ">= 0 or inf");
  EXPECT_EQ(positive().describe(), "> 0");
  EXPECT_EQ(non_positive().describe(), "<= 0");
  EXPECT_TRUE(unlimited().contains(kInf));
}

TEST(Range, IntersectionKeepsTheTighterBoundAndItsOpenness) {
  const Range both = positive().intersect(closed(0, 5));
  EXPECT_EQ(both.describe(), "(0, 5]");
  EXPECT_FALSE(both.contains(0));
  EXPECT_EQ(positive().intersect(closed(1e-3, 1e4)).describe(), "[0.001, 10000]");
  EXPECT_EQ(positive().intersect(unlimited()).describe(), "> 0");
  const Range torque{0, kInf, true, false, true};
  EXPECT_FALSE(torque.intersect(closed(0, 1e5)).contains(kInf)) << "inf only when both allow it";
  EXPECT_TRUE(torque.intersect(unlimited()).contains(kInf));
}

TEST(KeyRule, DescribesWhatIsAllowedWithItsUnit) {
  EXPECT_EQ(kMass.describe_allowed(), "[0.001, 10000] kg");
  EXPECT_EQ((KeyRule{"robot.dim", Integer, "", "", {}, {}, {"2", "3"}}).describe_allowed(), "2 or 3");
  EXPECT_EQ((KeyRule{"robot.kind", String, "", "", {}, {}, {"a", "b"}}).describe_allowed(), "one of \"a\", \"b\"");
  EXPECT_EQ((KeyRule{"body.size", Vector, "m", "", positive(), {}, {}, 3}).describe_allowed(),
            "3 numbers, each > 0 m");
  EXPECT_EQ((KeyRule{"n", Integer, "runs", "", any_finite(), closed(0, 10)}).describe_allowed(),
            "an integer [0, 10] runs");
}

TEST(ValueOrigin, NamesTheFileOrTheSetThatGaveTheValue) {
  ValueOrigin origin("robot.toml");
  EXPECT_EQ(error_of([&] { origin.fail("body.mass", "bad"); }), "robot.toml: body.mass: bad");
  origin.add_option_value("body.mass", "-1");
  EXPECT_TRUE(origin.set_by_option("body.mass"));
  EXPECT_FALSE(origin.set_by_option("leg.mass"));
  EXPECT_EQ(error_of([&] { origin.fail("body.mass", "bad"); }),
            "--set body.mass=-1 (robot file robot.toml): body.mass: bad");
  EXPECT_EQ(error_of([&] { origin.fail("leg.mass", "bad"); }), "robot.toml: leg.mass: bad");
}

TEST(ReadNumber, DomainInItsOwnWordsRangeWithItsUnit) {
  const ValueOrigin origin("t.toml");
  auto read = [&](const std::string& value) {
    const toml::table t = parse("body.mass = " + value);
    return read_number(*node_at(t, "body.mass"), kMass, origin);
  };
  EXPECT_EQ(read("10"), 10);  // an integer is a number
  EXPECT_EQ(read("0.001"), 1e-3);
  EXPECT_EQ(read("1e4"), 1e4);
  EXPECT_EQ(error_of([&] { read("-10.0"); }), "t.toml: body.mass: must be > 0, got -10");
  EXPECT_EQ(error_of([&] { read("nan"); }), "t.toml: body.mass: must be > 0, got nan");
  EXPECT_EQ(error_of([&] { read("1e-9"); }), "t.toml: body.mass: must be [0.001, 10000] kg, got 1e-09");
  EXPECT_EQ(error_of([&] { read("inf"); }), "t.toml: body.mass: must be > 0, got inf");
  EXPECT_EQ(error_of([&] { read("\"heavy\""); }), "t.toml: body.mass: must be a number, got a string");
}

TEST(ReadInteger, ChoicesOrRange) {
  const ValueOrigin origin("t.toml");
  const KeyRule dim{"robot.dim", Integer, "", "", {}, {}, {"2", "3"}};
  const KeyRule points{"contact.max_points", Integer, "", "", closed(1, 64)};
  const toml::table t = parse("robot.dim = 4\ncontact.max_points = 0\nrobot.name = 2.0\nn = 3\n");
  EXPECT_EQ(error_of([&] { read_integer(*node_at(t, "robot.dim"), dim, origin); }),
            "t.toml: robot.dim: must be 2 or 3, got 4");
  EXPECT_EQ(error_of([&] { read_integer(*node_at(t, "contact.max_points"), points, origin); }),
            "t.toml: contact.max_points: must be an integer [1, 64], got 0");
  EXPECT_EQ(error_of([&] { read_integer(*node_at(t, "robot.name"), dim, origin); }),
            "t.toml: robot.dim: must be an integer, got a number");
  EXPECT_EQ(read_integer(*node_at(t, "n"), dim, origin), 3);
}

TEST(ReadString, ChoicesAndEmptiness) {
  const ValueOrigin origin("t.toml");
  const KeyRule kind{"robot.kind", String, "", "", {}, {}, {"monopod", "biped"}};
  const KeyRule name{"robot.name", String, "", ""};
  const toml::table t = parse("a = \"hexapod\"\nb = \"\"\nc = 1\nd = \"biped\"");
  EXPECT_EQ(error_of([&] { read_string(*node_at(t, "a"), kind, origin); }),
            "t.toml: robot.kind: must be one of \"monopod\", \"biped\", got \"hexapod\"");
  EXPECT_EQ(error_of([&] { read_string(*node_at(t, "b"), name, origin); }), "t.toml: robot.name: must not be empty");
  EXPECT_EQ(error_of([&] { read_string(*node_at(t, "c"), name, origin); }),
            "t.toml: robot.name: must be a string, got an integer");
  EXPECT_EQ(read_string(*node_at(t, "d"), kind, origin), "biped");
}

TEST(ReadBoolean, OnlyTrueOrFalse) {
  const ValueOrigin origin("t.toml");
  const KeyRule track{"controller.track", Boolean, "", ""};
  const toml::table t = parse("a = true\nb = false\nc = 1\nd = \"true\"");
  EXPECT_TRUE(read_boolean(*node_at(t, "a"), track, origin));
  EXPECT_FALSE(read_boolean(*node_at(t, "b"), track, origin));
  EXPECT_EQ(error_of([&] { read_boolean(*node_at(t, "c"), track, origin); }),
            "t.toml: controller.track: must be true or false, got an integer");
  EXPECT_EQ(error_of([&] { read_boolean(*node_at(t, "d"), track, origin); }),
            "t.toml: controller.track: must be true or false, got a string");
  EXPECT_EQ(track.describe_allowed(), "true or false");
}

TEST(ReadVector, SizeAndEachElement) {
  const ValueOrigin origin("t.toml");
  const KeyRule size{"body.size", Vector, "m", "", positive(), closed(1e-3, 10), {}, 3};
  const KeyRule hips{"hips.positions", VectorList, "m", "", any_finite(), {}, {}, 2};
  const toml::table t = parse("a = [1, 2]\nb = [1, -2, 3]\nc = [1, 20, 3]\nd = [0.5, 1, 2.0]\n"
                              "e = []\nf = [[0, 1], [2]]\ng = [[0, 1], [2, 3.5]]");
  EXPECT_EQ(error_of([&] { read_vector(*node_at(t, "a"), size, origin); }),
            "t.toml: body.size: must be an array of 3 numbers");
  EXPECT_EQ(error_of([&] { read_vector(*node_at(t, "b"), size, origin); }),
            "t.toml: body.size: element 2 must be > 0, got -2");
  EXPECT_EQ(error_of([&] { read_vector(*node_at(t, "c"), size, origin); }),
            "t.toml: body.size: element 2 must be [0.001, 10] m, got 20");
  EXPECT_EQ(read_vector(*node_at(t, "d"), size, origin), (std::vector<double>{0.5, 1, 2}));
  EXPECT_NE(error_of([&] { read_vector_list(*node_at(t, "e"), hips, origin); }).find("non-empty array"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { read_vector_list(*node_at(t, "f"), hips, origin); }),
            "t.toml: hips.positions: must be an array of 2 numbers");
  EXPECT_EQ(read_vector_list(*node_at(t, "g"), hips, origin), (std::vector<std::vector<double>>{{0, 1}, {2, 3.5}}));
}

const TomlSchema kSchema({
    {"study.title", String, "", "a title"},
    {"study.duration_s", Number, "s", "run time", any_finite(), closed(1e-9, 1e6)},
    {"body.mass", Number, "kg", "body box mass", positive()},
    {"grid", Section, "", "axes another schema checks"},
});

TEST(TomlSchema, FindsDottedKeysAndListsTheirNeighbours) {
  ASSERT_NE(kSchema.find("body.mass"), nullptr);
  EXPECT_EQ(kSchema.find("body.mass")->unit, "kg");
  EXPECT_EQ(kSchema.find("body"), nullptr);
  EXPECT_EQ(kSchema.known_near("study.duration"), "allowed: study.title, study.duration_s");
  EXPECT_EQ(kSchema.known_near("bogus.key"), "allowed sections: study, body, grid");
}

TEST(TomlSchema, UnknownKeysAreNamedWithTheKnownOnes) {
  const ValueOrigin origin("t.toml");
  auto check = [&](const std::string& text) {
    return error_of([&] { kSchema.check_known_keys(parse(text), origin, " for a test"); });
  };
  EXPECT_EQ(check("[study]\ntitle = \"x\"\n[body]\nmass = 3\n[grid]\nanything.at.all = [1]\n"), "");
  EXPECT_EQ(check("[study]\nduration = 3"),
            "t.toml: study.duration: unknown key for a test (allowed: study.title, study.duration_s)");
  EXPECT_EQ(check("[grids]\nx = 1"), "t.toml: grids.x: unknown key for a test (allowed sections: study, body, grid)");
  EXPECT_EQ(check("body.mass.x = 1"), "t.toml: body.mass.x: unknown key for a test (allowed: body.mass)");
  EXPECT_EQ(check("study = 3"),
            "t.toml: study: must be a section [study], got an integer (allowed: study.title, study.duration_s)");
}

TEST(TomlSchema, MissingKeysAndSyntaxErrors) {
  const ValueOrigin origin("t.toml");
  EXPECT_EQ(error_of([&] { required(parse("[body]\n"), kMass, origin); }),
            "t.toml: body.mass: missing (expected [0.001, 10000] kg)");
  const toml::table t = parse("body.mass = 2");
  EXPECT_EQ(required(t, kMass, origin).value<double>(), 2.0);
  const std::string e = error_of([] { parse_toml("a = 1\nb = = 2\n", "bad.toml"); });
  EXPECT_EQ(e.rfind("bad.toml:2:", 0), 0u) << e;
  EXPECT_NE(e.find("syntax error"), std::string::npos) << e;
}

}  // namespace
}  // namespace hopsim
