// The ground's slope under a blind robot, from where its own feet landed: a
// least-squares plane through its last footholds (world frame). It needs no
// map: the feet are the robot's only terrain sensor.
#pragma once

#include <array>

#include "hopsim/core/geometry.hpp"

namespace hopsim {

class FootholdPlane {
 public:
  // planar: a 2D robot, whose ground varies along x only (the slope across is 0).
  explicit FootholdPlane(bool planar) : planar_(planar) {}
  void add(const Vec3& foothold);
  // dz/dx and dz/dy of the plane through the footholds kept, 0 with fewer
  // than two. Ridge-regularised: footholds spread less than about 0.1 m in
  // a direction say little of the slope along it, and it stays near 0.
  Vec2 gradient() const;
  int size() const { return count_; }

  static constexpr int kCapacity = 8;  // two strides of four feet: the newest ground only

 private:
  std::array<Vec3, kCapacity> footholds_{};
  int next_ = 0;
  int count_ = 0;
  bool planar_;
};

}  // namespace hopsim
