// What the robot programs print about their inputs and outputs: the
// robot-file keys (--list-keys) and the telemetry columns (--list-columns),
// as aligned text for people or JSON for tools.
#pragma once

#include <string>
#include <vector>

#include "hopsim/io/toml_schema.hpp"
#include "hopsim/run/telemetry.hpp"

namespace hopsim {

std::string key_listing(const std::vector<KeyRule>& rules);  // key, unit, allowed values, meaning
// {"robot": ..., "kind": ..., "keys": [{"key", "type", "unit", "allowed", "min", "max", ...}]}
std::string key_listing_json(const std::string& robot, const std::string& kind, const std::vector<KeyRule>& rules);

std::string column_listing(const std::vector<TelemetryColumn>& columns);  // name, unit, meaning
std::string column_listing_json(const std::vector<TelemetryColumn>& columns);  // {"columns": [{"name", "unit", "meaning"}]}

}  // namespace hopsim
