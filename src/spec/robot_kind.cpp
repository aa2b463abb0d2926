#include "hopsim/spec/robot_kind.hpp"

#include <algorithm>

#include "hopsim/core/errors.hpp"

namespace hopsim {

bool runs_in(const RobotKind& kind, int dim) { return std::find(kind.dims.begin(), kind.dims.end(), dim) != kind.dims.end(); }

std::string dim_rule(const RobotKind& kind) {
  if (kind.dims == std::vector<int>{2}) return "the " + kind.name + " is planar: must be 2";
  std::string allowed;
  for (int dim : kind.dims) allowed += (allowed.empty() ? "" : " or ") + std::to_string(dim);
  return "the " + kind.name + " must be " + allowed;
}

const RobotKind* find_kind(RobotKinds kinds, const std::string& name) {
  for (const RobotKind& kind : kinds)
    if (kind.name == name) return &kind;
  return nullptr;
}

std::string quoted_kind_names(RobotKinds kinds, const std::string& separator) {
  std::string names;
  for (const RobotKind& kind : kinds) names += (names.empty() ? "" : separator) + "\"" + kind.name + "\"";
  return names;
}

std::string kinds_with_gaits(RobotKinds kinds) {
  std::string names;
  for (const RobotKind& kind : kinds)
    if (!kind.gaits.empty()) names += (names.empty() ? "" : " or ") + kind.name;
  return names.empty() ? "none" : names;
}

void check_gait(const RobotKind& kind, const std::string& gait) {
  std::string known;
  for (const auto& name : kind.gaits) {
    if (name == gait) return;
    known += (known.empty() ? "" : ", ") + name;
  }
  throw InputError("gait \"" + gait + "\": unknown (known gaits: " + known + ")");
}

}  // namespace hopsim
