#include "hopsim/terrain/terrain_file.hpp"

#include <algorithm>
#include <string_view>

#include "hopsim/io/input_file.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/io/toml_schema.hpp"

namespace hopsim {
namespace {

using enum ValueType;

constexpr double kMaxCoordinate = 100000;  // m
constexpr double kMaxDefaultRunOn = 50;    // m of flat ground past the last shape by default

Range coordinate() { return closed(-kMaxCoordinate, kMaxCoordinate); }

const TomlSchema& file_schema() {
  static const TomlSchema schema({
      {"step", Section, "", "[[step]] tables: x_m, height_m"},
      {"slope", Section, "", "[[slope]] tables: from_x_m, to_x_m, angle_deg"},
      {"gap", Section, "", "[[gap]] tables: from_x_m, to_x_m"},
      {"stairs", Section, "", "[[stairs]] tables: from_x_m, riser_m, tread_m, count"},
      {"rough", Section, "", "[rough]: amplitude_m, wavelength_m, seed"},
      {"extent", Section, "", "[extent]: from_x_m, to_x_m, half_width_m (where the ground exists)"},
  });
  return schema;
}

const TomlSchema& step_schema() {
  static const TomlSchema schema({
      {"x_m", Number, "m", "where the ground rises", any_finite(), coordinate()},
      {"height_m", Number, "m", "by how much (negative: a step down)", any_finite(), closed(-2, 2)},
  });
  return schema;
}

const TomlSchema& slope_schema() {
  static const TomlSchema schema({
      {"from_x_m", Number, "m", "where the slope starts", any_finite(), coordinate()},
      {"to_x_m", Number, "m", "where it ends (after from_x_m)", any_finite(), coordinate()},
      {"angle_deg", Number, "deg", "its angle, positive climbing along +x", any_finite(), closed(-45, 45)},
  });
  return schema;
}

const TomlSchema& gap_schema() {
  static const TomlSchema schema({
      {"from_x_m", Number, "m", "where the ground stops", any_finite(), coordinate()},
      {"to_x_m", Number, "m", "where it starts again (after from_x_m)", any_finite(), coordinate()},
  });
  return schema;
}

const TomlSchema& stairs_schema() {
  static const TomlSchema schema({
      {"from_x_m", Number, "m", "the first riser", any_finite(), coordinate()},
      {"riser_m", Number, "m", "each step's rise (negative: down)", any_finite(), closed(-0.5, 0.5)},
      {"tread_m", Number, "m", "from one riser to the next", positive(), closed(0.05, 100)},
      {"count", Integer, "", "risers", any_finite(), closed(1, 1000)},
  });
  return schema;
}

const TomlSchema& rough_schema() {
  static const TomlSchema schema({
      {"amplitude_m", Number, "m", "heights are uniform in +-amplitude at lattice points", non_negative(), closed(0, 0.5)},
      {"wavelength_m", Number, "m", "the lattice's spacing", positive(), closed(0.05, 100)},
      {"seed", Integer, "", "the random heights' seed", non_negative(), closed(0, 1e15)},
  });
  return schema;
}

const TomlSchema& extent_schema() {
  static const TomlSchema schema({
      {"from_x_m", Number, "m", "the ground's start; default -10", any_finite(), coordinate()},
      {"to_x_m", Number, "m", "the ground's end; default 50 m past the last shape, at least 100", any_finite(),
       coordinate()},
      {"half_width_m", Number, "m", "3D: the ground spans |y| up to this; default 10", positive(), closed(0.1, 1000)},
  });
  return schema;
}

// Reads one table's keys into their numbers; where: "step[2]" (the message's key prefix).
class TableReader {
 public:
  TableReader(const toml::table& table, const TomlSchema& schema, std::string where, const ValueOrigin& origin)
      : table_(table), schema_(schema), where_(std::move(where)), origin_(origin) {
    schema_.check_known_keys(table_, origin_, " in " + where_);
  }
  std::string key(const char* name) const { return where_ + "." + name; }
  const toml::node* find(const char* name) const { return table_.get(name); }
  double number(const char* name) const { return read_number(required_node(name), rule(name), origin_); }
  double number_or(const char* name, double fallback) const {
    const toml::node* node = table_.get(name);
    return node ? read_number(*node, rule(name), origin_) : fallback;
  }
  long long integer(const char* name) const { return read_integer(required_node(name), rule(name), origin_); }

 private:
  KeyRule rule(const char* name) const {
    KeyRule r = *schema_.find(name);
    r.key = key(name);
    return r;
  }
  const toml::node& required_node(const char* name) const {
    const toml::node* node = table_.get(name);
    if (!node) origin_.fail(key(name), "missing (expected " + rule(name).describe_allowed() + ")");
    return *node;
  }

  const toml::table& table_;
  const TomlSchema& schema_;
  std::string where_;
  const ValueOrigin& origin_;
};

// Calls read(table, "name[i]") for each [[name]] table.
template <typename Read>
void for_each_entry(const toml::table& root, const char* name, const ValueOrigin& origin, Read read) {
  const toml::node* node = root.get(name);
  if (!node) return;
  const toml::array* list = node->as_array();
  if (!list || !list->is_array_of_tables())
    origin.fail(name, std::string("expected [[") + name + "]] tables (" + file_schema().find(name)->meaning + ")");
  for (size_t i = 0; i < list->size(); ++i)
    read(*list->get(i)->as_table(), std::string(name) + "[" + std::to_string(i + 1) + "]");
}

const toml::table* single_table(const toml::table& root, const char* name, const ValueOrigin& origin) {
  const toml::node* node = root.get(name);
  if (!node) return nullptr;
  const toml::table* table = node->as_table();
  if (!table) origin.fail(name, std::string("expected a [") + name + "] table (" + file_schema().find(name)->meaning + ")");
  return table;
}

void check_order(const TableReader& r, double from, double to, const ValueOrigin& origin) {
  if (to <= from)
    origin.fail(r.key("to_x_m"), "must be after from_x_m (" + message_decimal(from) + " m), got " + message_decimal(to));
}

}  // namespace

TerrainSpec parse_terrain(const std::string& toml_text, const std::string& source) {
  const ValueOrigin origin(source, "terrain file");
  const toml::table root = parse_toml(toml_text, source);
  file_schema().check_known_keys(root, origin);
  TerrainSpec spec;
  spec.source = source;
  double last_x = 0, first_x = 0;  // the shapes' span
  const auto span = [&](double from, double to) {
    first_x = std::min(first_x, from);
    last_x = std::max(last_x, to);
  };
  for_each_entry(root, "step", origin, [&](const toml::table& t, const std::string& where) {
    const TableReader r(t, step_schema(), where, origin);
    spec.steps.push_back({r.number("x_m"), r.number("height_m")});
    span(spec.steps.back().x_m, spec.steps.back().x_m);
  });
  for_each_entry(root, "slope", origin, [&](const toml::table& t, const std::string& where) {
    const TableReader r(t, slope_schema(), where, origin);
    const TerrainSlope s{r.number("from_x_m"), r.number("to_x_m"), r.number("angle_deg")};
    check_order(r, s.from_x_m, s.to_x_m, origin);
    spec.slopes.push_back(s);
    span(s.from_x_m, s.to_x_m);
  });
  for_each_entry(root, "gap", origin, [&](const toml::table& t, const std::string& where) {
    const TableReader r(t, gap_schema(), where, origin);
    const TerrainGap g{r.number("from_x_m"), r.number("to_x_m")};
    check_order(r, g.from_x_m, g.to_x_m, origin);
    spec.gaps.push_back(g);
    span(g.from_x_m, g.to_x_m);
  });
  for_each_entry(root, "stairs", origin, [&](const toml::table& t, const std::string& where) {
    const TableReader r(t, stairs_schema(), where, origin);
    const TerrainStairs s{r.number("from_x_m"), r.number("riser_m"), r.number("tread_m"),
                          static_cast<int>(r.integer("count"))};
    const double end = s.from_x_m + s.tread_m * s.count;
    if (end > kMaxCoordinate)
      origin.fail(where, "its last tread ends at " + message_decimal(end) + " m, beyond " +
                             message_decimal(kMaxCoordinate) + " m");
    spec.stairs.push_back(s);
    span(s.from_x_m, end);
  });
  if (const toml::table* t = single_table(root, "rough", origin)) {
    const TableReader r(*t, rough_schema(), "rough", origin);
    spec.rough = TerrainRough{r.number("amplitude_m"), r.number("wavelength_m"),
                              static_cast<std::uint64_t>(r.integer("seed"))};
  }
  spec.from_x_m = std::min(-10.0, first_x - 1);
  spec.to_x_m = std::min(kMaxCoordinate, std::max(100.0, last_x + kMaxDefaultRunOn));
  if (const toml::table* t = single_table(root, "extent", origin)) {
    const TableReader r(*t, extent_schema(), "extent", origin);
    spec.from_x_m = r.number_or("from_x_m", spec.from_x_m);
    spec.to_x_m = r.number_or("to_x_m", spec.to_x_m);
    spec.half_width_m = r.number_or("half_width_m", spec.half_width_m);
    check_order(r, spec.from_x_m, spec.to_x_m, origin);
  }
  return spec;
}

TerrainSpec load_terrain(const std::string& path) { return parse_terrain(read_input_file(path, "terrain file"), path); }

}  // namespace hopsim
