#include "hopsim/io/number_format.hpp"

#include <charconv>
#include <cstdio>

namespace hopsim {
namespace {

// Longest shortest form of a double: "-2.2250738585072014e-308", 24 characters.
constexpr int kShortestMax = 32;

}  // namespace

void append_shortest_decimal(std::string& out, double value) {
  char buffer[kShortestMax];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string shortest_decimal(double value) {
  std::string out;
  append_shortest_decimal(out, value);
  return out;
}

std::string fixed_decimal(double value, int decimals) {
  const int length = std::snprintf(nullptr, 0, "%.*f", decimals, value);
  std::string out(static_cast<size_t>(length), '\0');
  std::snprintf(out.data(), out.size() + 1, "%.*f", decimals, value);  // writes the terminator into size()
  return out;
}

}  // namespace hopsim
