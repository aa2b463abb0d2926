#include "hopsim/model/model_bodies.hpp"

#include <stdexcept>

namespace hopsim {

std::vector<ModelBody> model_bodies(int leg_count) {
  // The model creates them in this order: the body, then each hip's leg and slider.
  std::vector<ModelBody> bodies = {{"body", BodyRole::Body, -1}};
  for (int i = 0; i < leg_count; ++i) {
    bodies.push_back({"leg" + std::to_string(i + 1), BodyRole::Leg, i});
    bodies.push_back({"slider" + std::to_string(i + 1), BodyRole::Slider, i});
  }
  return bodies;
}

int body_index(const std::vector<ModelBody>& bodies, BodyRole role, int leg) {
  for (size_t k = 0; k < bodies.size(); ++k)
    if (bodies[k].role == role && bodies[k].leg == leg) return static_cast<int>(k);
  throw std::out_of_range("the model has no such body (role " + std::to_string(static_cast<int>(role)) + ", leg " +
                          std::to_string(leg) + ")");
}

}  // namespace hopsim
