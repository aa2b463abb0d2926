#include "hopsim/window/camera_control.hpp"

#include <cmath>
#include <numbers>

namespace hopsim {

double wrap_degrees(double degrees) {
  if (!std::isfinite(degrees)) return degrees;
  double wrapped = std::fmod(degrees, 360.0);  // (-360, 360)
  if (wrapped > 180) wrapped -= 360;
  if (wrapped <= -180) wrapped += 360;
  return wrapped;
}

PointerDrag press_button(PointerDrag drag, unsigned button, int x, int y) {
  drag.buttons |= button;
  drag.last_x = x;
  drag.last_y = y;
  return drag;
}

PointerDrag release_button(PointerDrag drag, unsigned button, int x, int y) {
  drag.buttons &= ~button;
  drag.last_x = x;
  drag.last_y = y;
  return drag;
}

Camera drag_view(const Camera& view, unsigned buttons, int dx, int dy) {
  Camera moved = view;
  if (buttons == 0) return moved;
  if (buttons == kLeftButton) {
    moved.hpr[0] += dx * 0.5;
    moved.hpr[1] += dy * 0.5;
  } else {
    const double side = 0.01 * dx;                                   // m, to the left of the heading
    const double forward = buttons == kRightButton ? 0.01 * dy : 0;  // m, along the heading
    const double heading = view.hpr[0] * std::numbers::pi / 180;
    const double s = std::sin(heading);
    const double c = std::cos(heading);
    moved.xyz[0] += -s * side + c * forward;
    moved.xyz[1] += c * side + s * forward;
    if (buttons == kMiddleButton || buttons == (kLeftButton | kRightButton)) moved.xyz[2] += 0.01 * dy;
  }
  for (int i = 0; i < 3; ++i) moved.hpr[i] = wrap_degrees(moved.hpr[i]);
  return moved;
}

PointerMotion move_pointer(const PointerDrag& drag, const Camera& view, int x, int y) {
  PointerMotion motion;
  motion.view = drag_view(view, drag.buttons, x - drag.last_x, y - drag.last_y);
  motion.drag = drag;
  motion.drag.last_x = x;
  motion.drag.last_y = y;
  return motion;
}

}  // namespace hopsim
