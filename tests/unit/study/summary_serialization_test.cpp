#include "hopsim/study/summary_serialization.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace hopsim {
namespace {

std::uint64_t bits(const SummaryValue& value) { return std::bit_cast<std::uint64_t>(std::get<double>(value)); }

TEST(SummarySerialization, EveryDoubleComesBackBitForBit) {
  const double values[] = {0.1 + 0.2,
                           -0.0,
                           5e-324,
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity(),
                           123456789012345683968.0,
                           -1.0 / 3};
  const std::string keys[] = {"sum", "negative_zero", "denormal", "largest", "minus_infinity", "infinity", "whole",
                              "third"};
  Summary summary;
  for (size_t i = 0; i < std::size(values); ++i) summary.set(keys[i], values[i]);
  const Summary back = deserialize_summary(serialize_summary(summary));
  ASSERT_EQ(back.fields.size(), std::size(values));
  for (size_t i = 0; i < std::size(values); ++i) {
    EXPECT_EQ(back.fields[i].first, keys[i]);
    EXPECT_EQ(bits(back.fields[i].second), std::bit_cast<std::uint64_t>(values[i])) << values[i];
  }
}

TEST(SummarySerialization, EveryKindOfValueKeepsItsTypeAndOrder) {
  Summary summary;
  summary.set("fall_reason", std::string("body touched the ground"));
  summary.set("steps", LONG_MAX);
  summary.set("falls", LONG_MIN);
  summary.set("fell", true);
  summary.set("upright", false);
  summary.set("gait", SummaryValue());
  summary.set("apex_median_m", std::nan(""));
  const Summary back = deserialize_summary(serialize_summary(summary));
  ASSERT_EQ(back.fields.size(), summary.fields.size());
  for (size_t i = 0; i < back.fields.size(); ++i) {
    EXPECT_EQ(back.fields[i].first, summary.fields[i].first);
    EXPECT_EQ(back.fields[i].second.index(), summary.fields[i].second.index()) << back.fields[i].first;
  }
  EXPECT_EQ(std::get<std::string>(back.fields[0].second), "body touched the ground");
  EXPECT_EQ(std::get<long>(back.fields[1].second), LONG_MAX);
  EXPECT_EQ(std::get<long>(back.fields[2].second), LONG_MIN);
  EXPECT_TRUE(std::get<bool>(back.fields[3].second));
  EXPECT_FALSE(std::get<bool>(back.fields[4].second));
  EXPECT_TRUE(std::isnan(std::get<double>(back.fields[6].second)));
}

TEST(SummarySerialization, OneFieldALineWithTabsAndNewlinesInStringsMadeSpaces) {
  Summary summary;
  summary.set("speed", 0.25);
  summary.set("note", std::string("two\tcolumns\nand lines"));
  EXPECT_EQ(serialize_summary(summary), "speed\td\t0.25\nnote\ts\ttwo columns and lines\n");
  EXPECT_EQ(std::get<std::string>(deserialize_summary(serialize_summary(summary)).fields[1].second),
            "two columns and lines");
}

TEST(SummarySerialization, AnEmptySummaryIsEmptyText) {
  EXPECT_EQ(serialize_summary(Summary{}), "");
  EXPECT_TRUE(deserialize_summary("").fields.empty());
}

TEST(SummarySerialization, MalformedLinesAreRefused) {
  for (const char* text : {"no tabs here\n", "key\td\n", "key\tdd\t1\n", "speed\td\t1\nbroken\n"})
    EXPECT_THROW(deserialize_summary(text), std::runtime_error) << text;
}

}  // namespace
}  // namespace hopsim
