// Numbers as text, one way for every output (telemetry, summaries, study
// CSVs and reports, the ffmpeg command line, messages).
#pragma once

#include <charconv>
#include <optional>
#include <string>
#include <string_view>

namespace hopsim {

// The shortest text that reads back as the same double (std::to_chars), so
// what is written is exact. Non-finite values come out as to_chars writes
// them (inf, -inf, nan, -nan); outputs that want something else there (JSON
// null, an empty CSV cell) decide before calling.
std::string shortest_decimal(double value);

// The same appended to out. Inline: telemetry writes every column of every
// step through it, and a call into the library cost 4-7 % of the formatting.
inline void append_shortest_decimal(std::string& out, double value) {
  char buffer[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// printf's "%.*f": decimals digits after the point, for tables people read.
std::string fixed_decimal(double value, int decimals);

// printf's "%.*g": at most `digits` significant digits.
std::string significant_decimal(double value, int digits);

// A value quoted in a message ("got 1e+300"): ten significant digits, so a
// value typed as 0.3 reads 0.3 even after arithmetic.
inline std::string message_decimal(double value) { return significant_decimal(value, 10); }

// The whole text as one finite decimal number ("1.5", "-2e3"); nothing
// otherwise (empty, trailing characters, inf, nan).
std::optional<double> parse_finite_decimal(std::string_view text);

}  // namespace hopsim
