// One X11 window of a fixed size that shows RGB8 frames (XPutImage through a
// back pixmap, so text drawn over a frame never flickers) and reports the
// keys, buttons and pointer motion it receives. Xlib stays inside this file
// pair: the rest of the program sees WindowEvent.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hopsim/window/window_keys.hpp"

namespace hopsim {

struct WindowEvent {
  enum class Kind { KeyTyped, ButtonDown, ButtonUp, PointerMoved, CloseRequested, Exposed };
  Kind kind = Kind::Exposed;
  char key = 0;          // KeyTyped: the character typed (0 for keys that type none)
  std::optional<ArrowKey> arrow;  // KeyTyped: an arrow key (key is then 0)
  bool ctrl = false;     // KeyTyped: Ctrl held
  unsigned button = 0;   // ButtonDown/Up: kLeftButton, kMiddleButton or kRightButton (camera_control)
  int x = 0;             // px, pointer position in the window
  int y = 0;             // px
};

// Text drawn over a frame: status lines from the top-left corner, help in a box at the top right.
struct WindowText {
  std::vector<std::string> status;  // top-left, one per line
  std::vector<std::string> help;    // a box at the top right; empty: none
};

class X11Window {
 public:
  // Opens $DISPLAY and maps a window of width x height px titled `title`.
  // Throws InputError naming --window and the display when there is no X
  // server to talk to, EnvironmentError for a visual it cannot draw into.
  X11Window(int width, int height, const std::string& title);
  ~X11Window();

  X11Window(const X11Window&) = delete;
  X11Window& operator=(const X11Window&) = delete;

  // Next event without waiting; false when none is queued.
  bool poll(WindowEvent& event);
  // Waits up to timeout_s for the next event; false when none came.
  bool wait(WindowEvent& event, double timeout_s);

  // Copies `rgb` (width x height x 3, rows top to bottom) to the window, then `text` over it.
  void show(const std::vector<std::uint8_t>& rgb, const WindowText& text);

  int width() const { return width_; }    // px
  int height() const { return height_; }  // px

 private:
  struct Xlib;  // display, window, pixmap, image: Xlib's types stay in the .cpp
  bool translate(WindowEvent& event);

  int width_ = 0;
  int height_ = 0;
  std::unique_ptr<Xlib> x_;
};

}  // namespace hopsim
