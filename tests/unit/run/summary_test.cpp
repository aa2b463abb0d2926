#include "hopsim/run/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hopsim {
namespace {

TEST(Summary, ValuesFormatAsJson) {
  EXPECT_EQ(format_value(std::monostate{}), "null");
  EXPECT_EQ(format_value(true), "true");
  EXPECT_EQ(format_value(false), "false");
  EXPECT_EQ(format_value(42L), "42");
  EXPECT_EQ(format_value(0.1), "0.1") << "shortest text that reads back to the same double";
  EXPECT_EQ(format_value(std::numeric_limits<double>::quiet_NaN()), "null") << "JSON has no NaN";
  EXPECT_EQ(format_value(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(format_value(std::string("a \"b\"\n")), "\"a \\\"b\\\"\\u000a\"");
}

TEST(Summary, SetReplacesAndKeepsTheOrder) {
  Summary s;
  s.set("b", 1L);
  s.set("a", 2.5);
  s.set("b", 3L);
  ASSERT_EQ(s.fields.size(), 2u);
  EXPECT_EQ(s.fields[0].first, "b");
  EXPECT_EQ(s.number("b"), 3);
  EXPECT_EQ(s.number("a"), 2.5);
  EXPECT_TRUE(std::isnan(s.number("missing")));
  EXPECT_EQ(s.find("missing"), nullptr);
}

TEST(Summary, TextIsAStringValueOrNothing) {
  Summary s;
  s.set("reason", std::string("fell"));
  s.set("count", 3L);
  EXPECT_EQ(s.text("reason"), "fell");
  EXPECT_EQ(s.text("count"), "") << "a number is no text";
  EXPECT_EQ(s.text("missing"), "");
}

TEST(Summary, JsonIsOneObjectInTableOrder) {
  Summary s;
  s.set("robot", std::string("monopod"));
  s.set("fell", false);
  s.set("apex_m", 0.5);
  EXPECT_EQ(summary_json(s), "{\n  \"robot\": \"monopod\",\n  \"fell\": false,\n  \"apex_m\": 0.5\n}\n");
}

}  // namespace
}  // namespace hopsim
