#include "hopsim/core/filters.hpp"

#include <cmath>
#include <numbers>

namespace hopsim {

LowPassFilter::LowPassFilter(double cutoff_rad_per_s, double step_s, double initial_input,
                             double initial_output)
    : wT_(cutoff_rad_per_s * step_s), previous_input_(initial_input), output_(initial_output) {}

double LowPassFilter::update(double input) {
  output_ = (wT_ * (input + previous_input_) + (2 - wT_) * output_) / (2 + wT_);
  previous_input_ = input;
  return output_;
}

DifferentiatingFilter::DifferentiatingFilter(double cutoff_rad_per_s, double step_s)
    : w_(cutoff_rad_per_s), wT_(cutoff_rad_per_s * step_s) {}

double DifferentiatingFilter::update(double input) {
  if (!started_) {
    started_ = true;
    previous_input_ = input;
  }
  output_ = (2 * w_ * (input - previous_input_) + (2 - wT_) * output_) / (2 + wT_);
  previous_input_ = input;
  return output_;
}

double AngleUnwrapper::update(double wrapped_rad) {
  if (!started_) {
    started_ = true;
    unwrapped_ = wrapped_rad;
  } else {
    double delta = wrapped_rad - previous_wrapped_;
    delta -= 2 * std::numbers::pi * std::round(delta / (2 * std::numbers::pi));
    unwrapped_ += delta;
  }
  previous_wrapped_ = wrapped_rad;
  return unwrapped_;
}

}  // namespace hopsim
