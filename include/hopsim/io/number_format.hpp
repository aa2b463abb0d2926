// Numbers as text, one way for every output (telemetry, summaries, study
// CSVs and reports, the ffmpeg command line).
#pragma once

#include <string>

namespace hopsim {

// The shortest text that reads back as the same double (std::to_chars), so
// what is written is exact. Non-finite values come out as to_chars writes
// them (inf, -inf, nan, -nan); outputs that want something else there (JSON
// null, an empty CSV cell) decide before calling.
std::string shortest_decimal(double value);
void append_shortest_decimal(std::string& out, double value);  // the same, without a string per value

// printf's "%.*f": decimals digits after the point, for tables people read.
std::string fixed_decimal(double value, int decimals);

}  // namespace hopsim
