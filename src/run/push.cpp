#include "hopsim/run/push.hpp"

#include <cmath>
#include <string_view>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/number_format.hpp"

namespace hopsim {

Vec3 push_force_at(const std::vector<Push>& pushes, long step, double step_s) {
  const double t = static_cast<double>(step) * step_s;
  Vec3 total = Vec3::Zero();
  for (const Push& push : pushes)
    if (push.at_s <= t + step_s / 2 && t + step_s / 2 < push.at_s + push.duration_s) total += push.force;
  return total;
}

void check_push(const Push& push, int dim, const std::string& where) {
  const auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
  if (!(push.at_s >= 0 && push.at_s <= 1e6)) fail("AT_S must be within [0, 1e+06] s, got " + message_decimal(push.at_s));
  for (int axis = 0; axis < 3; ++axis)
    if (!(std::abs(push.force[axis]) <= kMaxPushForce))
      fail(std::string("F") + "XYZ"[axis] + " must be within [-" + message_decimal(kMaxPushForce) + ", " +
           message_decimal(kMaxPushForce) + "] N, got " + message_decimal(push.force[axis]));
  if (dim == 2 && push.force.y() != 0)
    fail("FY must be 0 for a 2D robot (it moves in the x-z plane), got " + message_decimal(push.force.y()));
  if (!(push.duration_s > 0 && push.duration_s <= kMaxPushDuration))
    fail("DURATION_S must be within (0, " + message_decimal(kMaxPushDuration) + "] s, got " +
         message_decimal(push.duration_s));
}

Push parse_push_option(const std::string& text, int dim) {
  const std::string where = "--push " + text;
  double values[5];
  std::string_view rest = text;
  for (int i = 0; i < 5; ++i) {
    const size_t comma = rest.find(',');
    const bool last = i == 4;
    if (last != (comma == std::string_view::npos))
      throw InputError(where + ": expected AT_S,FX,FY,FZ,DURATION_S (five numbers: s, N, N, N, s)");
    const std::optional<double> value = parse_finite_decimal(rest.substr(0, comma));
    if (!value) throw InputError(where + ": expected AT_S,FX,FY,FZ,DURATION_S (five numbers: s, N, N, N, s)");
    values[i] = *value;
    if (!last) rest.remove_prefix(comma + 1);
  }
  Push push{values[0], {values[1], values[2], values[3]}, values[4]};
  check_push(push, dim, where);
  return push;
}

}  // namespace hopsim
