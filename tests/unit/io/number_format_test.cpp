#include "hopsim/io/number_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

namespace hopsim {
namespace {

double read_back(const std::string& text) {
  double v = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), v);
  EXPECT_EQ(result.ec, std::errc()) << text;
  EXPECT_EQ(result.ptr, text.data() + text.size()) << text;
  return v;
}

// Significant digits of a decimal text: those of the mantissa, leading zeros dropped.
int significant_digits(const std::string& text) {
  int digits = 0;
  bool leading = true;
  for (char c : text) {
    if (c == 'e') break;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++digits;
  }
  return digits;
}

TEST(ShortestDecimal, ReadsBackBitForBitWithNoDigitToSpare) {
  std::mt19937_64 bits(11);
  int checked = 0;
  while (checked < 20000) {
    const double v = std::bit_cast<double>(bits());
    if (!std::isfinite(v)) continue;
    ++checked;
    const std::string text = shortest_decimal(v);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(read_back(text)), std::bit_cast<std::uint64_t>(v)) << text;
    // One significant digit fewer, rounded as printf rounds, reads back as another double. (Whole
    // numbers are written in full when that is shorter than an exponent: 1e17..1e21 have exact digits.)
    const int digits = significant_digits(text);
    if (digits < 2 || text.find_first_of(".e") == std::string::npos) continue;
    char shorter[64];
    std::snprintf(shorter, sizeof shorter, "%.*e", digits - 2, v);
    ASSERT_NE(read_back(shorter), v) << text << " could be " << shorter;
  }
}

TEST(ShortestDecimal, PlainValuesStayPlain) {
  EXPECT_EQ(shortest_decimal(0.1), "0.1");
  EXPECT_EQ(shortest_decimal(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest_decimal(100), "100");
  EXPECT_EQ(shortest_decimal(123456789012345683968.0), "123456789012345683968");  // shorter than 1.2345678901234568e+20
  EXPECT_EQ(shortest_decimal(-0.0), "-0");
  EXPECT_EQ(shortest_decimal(1e-7), "1e-07");
  EXPECT_EQ(shortest_decimal(1e21), "1e+21");
  EXPECT_EQ(shortest_decimal(std::numeric_limits<double>::lowest()), "-1.7976931348623157e+308");
  EXPECT_EQ(shortest_decimal(-std::numeric_limits<double>::min()), "-2.2250738585072014e-308");
}

TEST(ShortestDecimal, NonFiniteValuesAsToCharsWritesThem) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(shortest_decimal(inf), "inf");
  EXPECT_EQ(shortest_decimal(-inf), "-inf");
  EXPECT_EQ(shortest_decimal(nan), "nan");
  EXPECT_EQ(shortest_decimal(-nan), "-nan");
}

TEST(ShortestDecimal, AppendsToWhatIsThere) {
  std::string row = "t,";
  append_shortest_decimal(row, 0.25);
  row += ',';
  append_shortest_decimal(row, -3);
  EXPECT_EQ(row, "t,0.25,-3");
}

TEST(FixedDecimal, RoundsToTheDigitsAsked) {
  EXPECT_EQ(fixed_decimal(3.14159, 3), "3.142");
  EXPECT_EQ(fixed_decimal(2.5, 0), "2");  // to even, as printf
  EXPECT_EQ(fixed_decimal(-0.004, 2), "-0.00");
  EXPECT_EQ(fixed_decimal(12, 2), "12.00");
}

TEST(FixedDecimal, LongValuesAreWrittenWhole) {
  const std::string text = fixed_decimal(1e70, 2);
  ASSERT_EQ(text.size(), 74u) << text;
  EXPECT_EQ(text.substr(text.size() - 3), ".00");
  EXPECT_EQ(std::strtod(text.c_str(), nullptr), 1e70);
}

TEST(SignificantDecimal, AtMostTheDigitsAskedInTheShorterForm) {
  EXPECT_EQ(significant_decimal(0.001, 6), "0.001");
  EXPECT_EQ(significant_decimal(10000, 6), "10000");
  EXPECT_EQ(significant_decimal(1e-5, 6), "1e-05");
  EXPECT_EQ(significant_decimal(3.14159265, 3), "3.14");
  EXPECT_EQ(significant_decimal(1234567, 6), "1.23457e+06");
}

TEST(MessageDecimal, TenDigitsSoArithmeticDoesNotShow) {
  EXPECT_EQ(message_decimal(0.1 + 0.2), "0.3");
  EXPECT_EQ(message_decimal(1e300), "1e+300");
  EXPECT_EQ(message_decimal(-2.5), "-2.5");
  EXPECT_EQ(message_decimal(100), "100");
}

TEST(ParseFiniteDecimal, TheWholeTextAsOneFiniteNumber) {
  EXPECT_EQ(parse_finite_decimal("1.5"), 1.5);
  EXPECT_EQ(parse_finite_decimal("-2e3"), -2000);
  EXPECT_FALSE(parse_finite_decimal(""));
  EXPECT_FALSE(parse_finite_decimal("1.5x"));
  EXPECT_FALSE(parse_finite_decimal(" 1"));
  EXPECT_FALSE(parse_finite_decimal("inf"));
  EXPECT_FALSE(parse_finite_decimal("nan"));
}

}  // namespace
}  // namespace hopsim
