// An off-screen OpenGL context and framebuffer (OSMesa, software rendering),
// so frames can be drawn with no display and no GPU. Creating the context is
// kept apart from drawing: the renderer only asks for it to be made current.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

struct osmesa_context;  // OSMesa's opaque context (OSMesaContext is a pointer to it)

namespace hopsim {

// Framebuffer sizes this OSMesa build accepts, in pixels.
struct FramebufferLimits {
  int min_width = 16;   // px
  int min_height = 16;  // px
  int max_width = 0;    // px, OSMESA_MAX_WIDTH
  int max_height = 0;   // px, OSMESA_MAX_HEIGHT
};

class OffscreenContext {
 public:
  static FramebufferLimits limits();

  // Throws InputError "<option> WxH: OSMesa cannot allocate that framebuffer
  // (allowed 16x16 .. MAXxMAX)" when the size is outside the limits.
  static void check_size(int width, int height, std::string_view option = "--size");

  // An RGBA8 colour buffer with a 24-bit depth buffer, compatibility profile
  // (fixed-function GL). Throws InputError for sizes that cannot be
  // allocated, EnvironmentError when OSMesa itself fails.
  OffscreenContext(int width, int height);
  ~OffscreenContext();

  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // OSMesa's current context is per thread: call before any GL call, on the
  // thread that draws. Cheap when this context is already current there.
  void make_current();

  int width() const { return width_; }    // px
  int height() const { return height_; }  // px

 private:
  int width_ = 0;                           // px
  int height_ = 0;                          // px
  osmesa_context* context_ = nullptr;       // owned
  std::vector<std::uint8_t> color_buffer_;  // width x height RGBA8, OSMesa draws here
};

}  // namespace hopsim
