// drawstuff's mouse controls as pure functions (no X): which buttons are
// held, where the pointer was last seen, and how a drag moves the viewpoint.
#pragma once

#include "hopsim/render/scene.hpp"

namespace hopsim {

// drawstuff's button bits; a drag's mode is the set held.
inline constexpr unsigned kLeftButton = 1;
inline constexpr unsigned kMiddleButton = 2;
inline constexpr unsigned kRightButton = 4;

struct PointerDrag {
  unsigned buttons = 0;  // kLeftButton | kMiddleButton | kRightButton held now
  int last_x = 0;        // px, where the pointer was at the last event
  int last_y = 0;        // px
};

// Wraps an angle into (-180, 180] degrees.
double wrap_degrees(double degrees);

// A button goes down or up at (x, y): both remember the pointer's position
// (drawstuff's release stored x into y; here y is y).
PointerDrag press_button(PointerDrag drag, unsigned button, int x, int y);
PointerDrag release_button(PointerDrag drag, unsigned button, int x, int y);

// Moves the viewpoint by (dx, dy) px with `buttons` held, as drawstuff does:
// left alone turns (heading += dx/2, pitch += dy/2 degrees); right alone
// moves sideways 0.01 dx and forward 0.01 dy m along the heading; middle, or
// left and right together, moves sideways 0.01 dx and up 0.01 dy m; any
// other set held moves sideways only. Angles come back wrapped.
Camera drag_view(const Camera& view, unsigned buttons, int dx, int dy);

// The pointer moved to (x, y): the viewpoint after the drag and the new last position.
struct PointerMotion {
  PointerDrag drag;
  Camera view;
};
PointerMotion move_pointer(const PointerDrag& drag, const Camera& view, int x, int y);

}  // namespace hopsim
