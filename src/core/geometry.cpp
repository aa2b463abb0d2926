#include "hopsim/core/geometry.hpp"

#include <cmath>

namespace hopsim {

Quaternion quaternion_from_wxyz(const double wxyz[4]) { return Quaternion(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); }

double quaternion_component_wxyz(const Quaternion& q, int index) {
  return index == 0 ? q.w() : q.vec()[index - 1];
}

Rotation rotation_from_ode(const double ode_matrix3[12]) {
  Rotation r;
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column) r(row, column) = ode_matrix3[4 * row + column];
  return r;
}

Rotation rotation_from_quaternion(const Quaternion& q) { return q.toRotationMatrix(); }

Vec2 rotate_about_z(const Vec2& v, double angle) {
  // Written out rather than Eigen::Rotation2D so the products and sums keep
  // the order the laws were measured with (telemetry stays bit-identical).
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

}  // namespace hopsim
