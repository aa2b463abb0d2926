#include "hopsim/window/x11_window.hpp"

#include <sys/select.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>

#include "hopsim/core/errors.hpp"
#include "hopsim/window/camera_control.hpp"

// Last: Xlib's macros (None, Success, Status, ...) would break Eigen's headers.
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

namespace hopsim {

struct X11Window::Xlib {
  Display* display = nullptr;
  Window window = 0;
  Pixmap back = 0;  // the frame and its text are drawn here, then copied to the window
  GC gc = nullptr;
  Atom delete_window = 0;
  XImage* image = nullptr;             // wraps `pixels`
  std::vector<std::uint32_t> pixels;  // width x height, in the visual's layout
  unsigned long red_mask = 0, green_mask = 0, blue_mask = 0;
};

namespace {

// Places an 8-bit channel value under a visual's mask (e.g. 0xff0000).
std::uint32_t channel(std::uint8_t value, unsigned long mask) {
  if (mask == 0) return 0;
  const int shift = std::countr_zero(mask);
  const int bits = std::popcount(mask);
  const std::uint32_t scaled = bits >= 8 ? static_cast<std::uint32_t>(value) << (bits - 8) : value >> (8 - bits);
  return scaled << shift;
}

unsigned x_button(unsigned button) {
  switch (button) {
    case Button1: return kLeftButton;
    case Button2: return kMiddleButton;
    case Button3: return kRightButton;
    default: return 0;  // the wheel and others do nothing
  }
}

}  // namespace

X11Window::X11Window(int width, int height, const std::string& title)
    : width_(width), height_(height), x_(std::make_unique<Xlib>()) {
  const char* display_name = std::getenv("DISPLAY");
  x_->display = XOpenDisplay(nullptr);
  if (x_->display == nullptr) {
    throw InputError(std::string("--window: cannot open the X display ") +
                     (display_name && *display_name ? "'" + std::string(display_name) + "'"
                                                    : std::string("($DISPLAY is not set)")) +
                     " (run under an X server, e.g. xvfb-run, or leave out --window)");
  }
  Display* display = x_->display;
  const int screen = DefaultScreen(display);
  XVisualInfo wanted{};
  wanted.visual = DefaultVisual(display, screen);
  wanted.visualid = XVisualIDFromVisual(wanted.visual);
  int found = 0;
  XVisualInfo* info = XGetVisualInfo(display, VisualIDMask, &wanted, &found);
  const bool true_color = info != nullptr && found > 0 && info->c_class == TrueColor;
  if (info) {
    x_->red_mask = info->red_mask;
    x_->green_mask = info->green_mask;
    x_->blue_mask = info->blue_mask;
    XFree(info);
  }
  const int depth = DefaultDepth(display, screen);
  if (!true_color || depth < 15) {
    XCloseDisplay(display);
    x_->display = nullptr;
    throw EnvironmentError("--window: the X display's default visual is not TrueColor of 15 bits or more");
  }
  x_->window = XCreateSimpleWindow(display, RootWindow(display, screen), 0, 0, static_cast<unsigned>(width),
                                   static_cast<unsigned>(height), 0, BlackPixel(display, screen),
                                   BlackPixel(display, screen));
  XStoreName(display, x_->window, title.c_str());
  XSizeHints* hints = XAllocSizeHints();  // a fixed size: the renderer draws exactly --size
  hints->flags = PMinSize | PMaxSize;
  hints->min_width = hints->max_width = width;
  hints->min_height = hints->max_height = height;
  XSetWMNormalHints(display, x_->window, hints);
  XFree(hints);
  x_->delete_window = XInternAtom(display, "WM_DELETE_WINDOW", False);
  XSetWMProtocols(display, x_->window, &x_->delete_window, 1);
  XSelectInput(display, x_->window,
               KeyPressMask | ButtonPressMask | ButtonReleaseMask | PointerMotionMask | ExposureMask |
                   StructureNotifyMask);
  x_->back = XCreatePixmap(display, x_->window, static_cast<unsigned>(width), static_cast<unsigned>(height),
                           static_cast<unsigned>(depth));
  x_->gc = XCreateGC(display, x_->window, 0, nullptr);
  x_->pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  x_->image = XCreateImage(display, DefaultVisual(display, screen), static_cast<unsigned>(depth), ZPixmap, 0,
                           reinterpret_cast<char*>(x_->pixels.data()), static_cast<unsigned>(width),
                           static_cast<unsigned>(height), 32, 0);
  if (x_->image == nullptr || x_->image->bits_per_pixel != 32) {
    if (x_->image) {
      x_->image->data = nullptr;  // ours, not Xlib's to free
      XDestroyImage(x_->image);
    }
    XFreeGC(display, x_->gc);
    XFreePixmap(display, x_->back);
    XDestroyWindow(display, x_->window);
    XCloseDisplay(display);
    x_->display = nullptr;
    throw EnvironmentError("--window: the X display does not take 32-bit pixel images");
  }
  XMapWindow(display, x_->window);
  XFlush(display);
}

X11Window::~X11Window() {
  if (x_->display == nullptr) return;
  x_->image->data = nullptr;  // the pixels are a vector's
  XDestroyImage(x_->image);
  XFreeGC(x_->display, x_->gc);
  XFreePixmap(x_->display, x_->back);
  XDestroyWindow(x_->display, x_->window);
  XCloseDisplay(x_->display);
}

bool X11Window::translate(WindowEvent& event) {
  XEvent x_event;
  XNextEvent(x_->display, &x_event);
  switch (x_event.type) {
    case KeyPress: {
      char text[8];
      KeySym symbol = 0;
      XLookupString(&x_event.xkey, text, sizeof text, &symbol, nullptr);  // the symbol with Shift, without Ctrl
      event.kind = WindowEvent::Kind::KeyTyped;
      event.key = symbol >= 0x20 && symbol < 0x7f ? static_cast<char>(symbol) : 0;
      switch (symbol) {
        case XK_Up: event.arrow = ArrowKey::Up; break;
        case XK_Down: event.arrow = ArrowKey::Down; break;
        case XK_Left: event.arrow = ArrowKey::Left; break;
        case XK_Right: event.arrow = ArrowKey::Right; break;
        default: break;
      }
      event.ctrl = (x_event.xkey.state & ControlMask) != 0;
      event.x = x_event.xkey.x;
      event.y = x_event.xkey.y;
      return true;
    }
    case ButtonPress:
    case ButtonRelease:
      event.kind = x_event.type == ButtonPress ? WindowEvent::Kind::ButtonDown : WindowEvent::Kind::ButtonUp;
      event.button = x_button(x_event.xbutton.button);
      event.x = x_event.xbutton.x;
      event.y = x_event.xbutton.y;
      return event.button != 0;
    case MotionNotify:
      event.kind = WindowEvent::Kind::PointerMoved;
      event.x = x_event.xmotion.x;
      event.y = x_event.xmotion.y;
      return true;
    case Expose:
      if (x_event.xexpose.count != 0) return false;  // only the last of a series
      XCopyArea(x_->display, x_->back, x_->window, x_->gc, 0, 0, static_cast<unsigned>(width_),
                static_cast<unsigned>(height_), 0, 0);
      event.kind = WindowEvent::Kind::Exposed;
      return true;
    case ClientMessage:
      if (static_cast<Atom>(x_event.xclient.data.l[0]) != x_->delete_window) return false;
      event.kind = WindowEvent::Kind::CloseRequested;
      return true;
    default:
      return false;
  }
}

bool X11Window::poll(WindowEvent& event) {
  while (XPending(x_->display) > 0) {
    event = WindowEvent{};
    if (translate(event)) return true;
  }
  return false;
}

bool X11Window::wait(WindowEvent& event, double timeout_s) {
  if (poll(event)) return true;
  const int fd = ConnectionNumber(x_->display);
  fd_set readable;
  FD_ZERO(&readable);
  FD_SET(fd, &readable);
  const double clamped = std::clamp(timeout_s, 0.0, 10.0);
  timeval timeout{};
  timeout.tv_sec = static_cast<long>(clamped);
  timeout.tv_usec = static_cast<long>((clamped - std::floor(clamped)) * 1e6);
  if (select(fd + 1, &readable, nullptr, nullptr, &timeout) <= 0) return false;
  return poll(event);
}

void X11Window::show(const std::vector<std::uint8_t>& rgb, const WindowText& text) {
  const std::size_t count = x_->pixels.size();
  if (rgb.size() < count * 3) return;
  for (std::size_t i = 0; i < count; ++i) {
    x_->pixels[i] = channel(rgb[3 * i], x_->red_mask) | channel(rgb[3 * i + 1], x_->green_mask) |
                    channel(rgb[3 * i + 2], x_->blue_mask);
  }
  Display* display = x_->display;
  XPutImage(display, x_->back, x_->gc, x_->image, 0, 0, 0, 0, static_cast<unsigned>(width_),
            static_cast<unsigned>(height_));
  const unsigned long white = WhitePixel(display, DefaultScreen(display));
  const unsigned long black = BlackPixel(display, DefaultScreen(display));
  // Each line twice, black one pixel down-right under white: legible on sky and ground alike.
  auto draw_line = [&](int x, int y, const std::string& line) {
    XSetForeground(display, x_->gc, black);
    XDrawString(display, x_->back, x_->gc, x + 1, y + 1, line.c_str(), static_cast<int>(line.size()));
    XSetForeground(display, x_->gc, white);
    XDrawString(display, x_->back, x_->gc, x, y, line.c_str(), static_cast<int>(line.size()));
  };
  constexpr int kLineHeight = 14;  // px, the server's default "fixed" font is 13 px high
  for (std::size_t i = 0; i < text.status.size(); ++i)
    draw_line(6, 16 + static_cast<int>(i) * kLineHeight, text.status[i]);
  if (!text.help.empty()) {
    // Top right, under the status lines, clear of a robot framed in the middle.
    constexpr int kBoxWidth = 396;  // px, the longest help line in the fixed font and a margin
    const int box_height = static_cast<int>(text.help.size()) * kLineHeight + 12;
    const int top = 16 + static_cast<int>(text.status.size()) * kLineHeight;
    const int left = std::max(8, width_ - kBoxWidth);
    XSetForeground(display, x_->gc, black);
    XFillRectangle(display, x_->back, x_->gc, left - 8, top, kBoxWidth, static_cast<unsigned>(box_height));
    for (std::size_t i = 0; i < text.help.size(); ++i)
      draw_line(left, top + 16 + static_cast<int>(i) * kLineHeight, text.help[i]);
  }
  XCopyArea(display, x_->back, x_->window, x_->gc, 0, 0, static_cast<unsigned>(width_),
            static_cast<unsigned>(height_), 0, 0);
  XFlush(display);
}

}  // namespace hopsim
