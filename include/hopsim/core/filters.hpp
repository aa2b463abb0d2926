// Discrete filters, each an object with its own state (the reference code's
// static arrays made two simulations in one process share them).
#pragma once

namespace hopsim {

// First-order low-pass w/(s + w), bilinear (Tustin) form:
// y_n = (wT (x_n + x_{n-1}) + (2 - wT) y_{n-1}) / (2 + wT).
class LowPassFilter {
 public:
  LowPassFilter(double cutoff_rad_per_s, double step_s, double initial_input = 0,
                double initial_output = 0);
  double update(double input);
  double value() const { return output_; }

 private:
  double wT_;
  double previous_input_;
  double output_;
};

// Low-pass differentiating filter w s/(s + w), thesis eq. 2.15/2.16:
// y_n = (2w (x_n - x_{n-1}) + (2 - wT) y_{n-1}) / (2 + wT).
// It starts from its first sample (x_{-1} = x_0, y_{-1} = 0), so a constant
// signal reads zero rate from the start.
class DifferentiatingFilter {
 public:
  DifferentiatingFilter(double cutoff_rad_per_s, double step_s);
  double update(double input);
  double value() const { return output_; }

 private:
  double w_;
  double wT_;
  bool started_ = false;
  double previous_input_ = 0;
  double output_ = 0;
};

// Turns an angle that wraps at +-pi into a continuous one, so a filter
// differentiating it sees no 2*pi jumps.
class AngleUnwrapper {
 public:
  double update(double wrapped_rad);
  double value() const { return unwrapped_; }

 private:
  bool started_ = false;
  double previous_wrapped_ = 0;
  double unwrapped_ = 0;
};

}  // namespace hopsim
