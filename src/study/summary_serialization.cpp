#include "hopsim/study/summary_serialization.hpp"

#include <charconv>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "hopsim/io/number_format.hpp"

namespace hopsim {

std::string serialize_summary(const Summary& summary) {
  std::string out;
  for (const auto& [key, value] : summary.fields) {
    out += key;
    out += '\t';
    if (auto s = std::get_if<std::string>(&value)) {
      out += "s\t";
      for (char c : *s) out += (c == '\n' || c == '\t') ? ' ' : c;
    } else if (auto d = std::get_if<double>(&value)) {
      out += "d\t" + shortest_decimal(*d);
    } else if (auto l = std::get_if<long>(&value)) {
      out += "l\t" + std::to_string(*l);
    } else if (auto b = std::get_if<bool>(&value)) {
      out += std::string("b\t") + (*b ? "1" : "0");
    } else {
      out += "n\t";
    }
    out += '\n';
  }
  return out;
}

Summary deserialize_summary(const std::string& text) {
  Summary summary;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    size_t tab1 = line.find('\t');
    if (tab1 == std::string::npos || line.size() < tab1 + 3 || line[tab1 + 2] != '\t')
      throw std::runtime_error("malformed result line from a worker: " + line);
    const std::string key = line.substr(0, tab1), value = line.substr(tab1 + 3);
    switch (line[tab1 + 1]) {
      case 's':
        summary.fields.emplace_back(key, value);
        break;
      case 'd': {
        double v = std::numeric_limits<double>::quiet_NaN();
        std::from_chars(value.data(), value.data() + value.size(), v);
        summary.fields.emplace_back(key, v);
        break;
      }
      case 'l':
        summary.fields.emplace_back(key, std::strtol(value.c_str(), nullptr, 10));
        break;
      case 'b':
        summary.fields.emplace_back(key, value == "1");
        break;
      default:
        summary.fields.emplace_back(key, SummaryValue());
        break;
    }
  }
  return summary;
}

}  // namespace hopsim
