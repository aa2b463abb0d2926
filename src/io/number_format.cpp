#include "hopsim/io/number_format.hpp"

#include <cmath>
#include <cstdio>

namespace hopsim {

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

std::string significant_decimal(double value, int digits) {
  const int length = std::snprintf(nullptr, 0, "%.*g", digits, value);
  std::string out(static_cast<size_t>(length), '\0');
  std::snprintf(out.data(), out.size() + 1, "%.*g", digits, value);
  return out;
}

std::optional<double> parse_finite_decimal(std::string_view text) {
  double value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

}  // namespace hopsim
