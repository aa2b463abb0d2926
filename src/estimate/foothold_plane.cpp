#include "hopsim/estimate/foothold_plane.hpp"

namespace hopsim {

namespace {
// m^2: one foothold 0.1 m off the others' centre weighs as much as the
// prior of level ground.
constexpr double kRidge = 0.01;
}  // namespace

void FootholdPlane::add(const Vec3& foothold) {
  footholds_[next_] = foothold;
  next_ = (next_ + 1) % kCapacity;
  if (count_ < kCapacity) ++count_;
}

Vec2 FootholdPlane::gradient() const {
  if (count_ < 2) return Vec2::Zero();
  Vec3 mean = Vec3::Zero();
  for (int i = 0; i < count_; ++i) mean += footholds_[i];
  mean /= count_;
  Eigen::Matrix2d spread = kRidge * Eigen::Matrix2d::Identity();
  Vec2 rise = Vec2::Zero();
  for (int i = 0; i < count_; ++i) {
    const Vec3 d = footholds_[i] - mean;
    const Vec2 across = planar_ ? Vec2(d.x(), 0) : Vec2(d.x(), d.y());
    spread += across * across.transpose();
    rise += across * d.z();
  }
  return spread.ldlt().solve(rise);
}

}  // namespace hopsim
