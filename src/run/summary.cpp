#include "hopsim/run/summary.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "hopsim/io/number_format.hpp"

namespace hopsim {

void Summary::set(const std::string& key, SummaryValue value) {
  for (auto& [k, v] : fields)
    if (k == key) {
      v = std::move(value);
      return;
    }
  fields.emplace_back(key, std::move(value));
}

const SummaryValue* Summary::find(const std::string& key) const {
  for (const auto& [k, v] : fields)
    if (k == key) return &v;
  return nullptr;
}

std::string Summary::text(const std::string& key) const {
  const SummaryValue* v = find(key);
  return v && std::holds_alternative<std::string>(*v) ? std::get<std::string>(*v) : std::string();
}

double Summary::number(const std::string& key) const {
  const SummaryValue* v = find(key);
  if (!v) return std::numeric_limits<double>::quiet_NaN();
  if (auto d = std::get_if<double>(v)) return *d;
  if (auto l = std::get_if<long>(v)) return static_cast<double>(*l);
  if (auto b = std::get_if<bool>(v)) return *b ? 1 : 0;
  return std::numeric_limits<double>::quiet_NaN();
}

Summary make_summary(const RunReport& r) {
  const RunMetrics& m = r.metrics;
  const double simulated = static_cast<double>(r.steps) * r.spec->sim.step;
  Summary s;
  s.set("robot", r.spec->name);
  s.set("dim", static_cast<long>(r.spec->dim));
  s.set("gait", r.gait ? SummaryValue(*r.gait) : SummaryValue());
  s.set("duration_s", r.duration_s);
  s.set("step_s", r.spec->sim.step);
  s.set("steps", r.steps);
  s.set("fell", r.fall.fell);
  s.set("fall_time_s", r.fall.fell ? SummaryValue(r.fall.time) : SummaryValue());
  s.set("fall_reason", r.fall.fell ? SummaryValue(r.fall.reason) : SummaryValue());
  s.set("hops", m.hops);
  s.set("apex_median_m", m.apex_median_m);
  s.set("apex_min_m", m.apex_min_m);
  s.set("apex_max_m", m.apex_max_m);
  s.set("pitch_mean_deg", m.pitch_mean_deg);
  s.set("pitch_rms_deg", m.pitch_rms_deg);
  s.set("pitch_max_abs_deg", m.pitch_max_abs_deg);
  s.set("roll_mean_deg", m.roll_mean_deg);
  s.set("roll_rms_deg", m.roll_rms_deg);
  s.set("roll_max_abs_deg", m.roll_max_abs_deg);
  s.set("speed_x_mean_mps", m.speed_x_mean_mps);
  s.set("speed_y_mean_mps", m.speed_y_mean_mps);
  s.set("drift_y_m", m.drift_y_m);
  s.set("yaw_end_deg", m.yaw_end_deg);
  s.set("hop_period_median_s", m.hop_period_median_s);
  s.set("stance_time_median_s", m.stance_time_median_s);
  for (const auto& [key, count] : r.controller_counts) s.set(key, count);
  s.set("wall_s", r.wall_s);
  s.set("steps_per_s", r.wall_s > 0 ? static_cast<double>(r.steps) / r.wall_s : std::nan(""));
  s.set("realtime_factor", r.wall_s > 0 ? simulated / r.wall_s : std::nan(""));
  return s;
}

namespace {
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}
}  // namespace

std::string format_value(const SummaryValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::monostate>) {
          return "null";
        } else if constexpr (std::is_same_v<V, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<V, long>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<V, double>) {
          return std::isfinite(v) ? shortest_decimal(v) : "null";
        } else {
          return json_string(v);
        }
      },
      value);
}

std::string summary_json(const Summary& summary) {
  std::string out = "{\n";
  for (size_t i = 0; i < summary.fields.size(); ++i) {
    out += "  " + json_string(summary.fields[i].first) + ": " + format_value(summary.fields[i].second);
    out += i + 1 < summary.fields.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

std::string summary_text(const Summary& s) {
  auto num = [&](const char* key, int decimals) {
    double v = s.number(key);
    return std::isfinite(v) ? fixed_decimal(v, decimals) : std::string("n/a");
  };
  auto text = [&](const char* key) { return s.text(key); };
  std::ostringstream out;
  out << text("robot") << " (" << num("dim", 0) << "D";
  if (!text("gait").empty()) out << ", " << text("gait");
  out << "): " << num("duration_s", 2) << " s planned, " << num("steps", 0) << " steps of "
      << num("step_s", 4) << " s; " << num("wall_s", 3) << " s wall, " << num("realtime_factor", 0)
      << "x real time\n";
  if (!text("terrain").empty())
    out << "  terrain " << text("terrain") << ": reached x = " << num("x_end_m", 2) << " m, ground "
        << num("ground_end_m", 3) << " m there; " << num("touchdowns_in_gaps", 0) << " of " << num("touchdowns", 0)
        << " touchdowns in gaps\n";
  if (s.number("fell") > 0)
    out << "  result: FELL at " << num("fall_time_s", 3) << " s (" << text("fall_reason") << ")\n";
  else
    out << "  result: did not fall\n";
  out << "  statistics over the second half (" << num("duration_s", 2) << " s run):\n";
  out << "  hops " << num("hops", 0) << "; apex median " << num("apex_median_m", 3) << " m (min "
      << num("apex_min_m", 3) << ", max " << num("apex_max_m", 3) << "); period "
      << num("hop_period_median_s", 3) << " s; stance " << num("stance_time_median_s", 3) << " s\n";
  out << "  pitch mean " << num("pitch_mean_deg", 2) << ", rms " << num("pitch_rms_deg", 2) << ", max |"
      << num("pitch_max_abs_deg", 2) << "| deg; roll mean " << num("roll_mean_deg", 2) << ", rms "
      << num("roll_rms_deg", 2) << ", max |" << num("roll_max_abs_deg", 2) << "| deg\n";
  out << "  speed x " << num("speed_x_mean_mps", 3) << " m/s, y " << num("speed_y_mean_mps", 3)
      << " m/s; lateral drift " << num("drift_y_m", 3) << " m; yaw at end " << num("yaw_end_deg", 2)
      << " deg\n";
  for (const auto& [key, value] : s.fields)
    if (key.rfind("stance_count", 0) == 0 || key == "frames" || key == "render_s" || key == "encode_s")
      out << "  " << key << " " << format_value(value) << "\n";
  return out.str();
}

}  // namespace hopsim
