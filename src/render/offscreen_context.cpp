#include "hopsim/render/offscreen_context.hpp"

#include <GL/osmesa.h>

#include <new>
#include <string>

#include "hopsim/core/errors.hpp"

#if defined(__SANITIZE_ADDRESS__)
// Mesa 22's OSMesa keeps a framebuffer record per context in a global list
// that it never frees; without this, LeakSanitizer fails every program that
// renders. Only allocations made inside libOSMesa are exempt. (A program
// defining its own __lsan_default_suppressions must include this line.)
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
// Without this LeakSanitizer reports the suppression it used on stderr at
// exit, and a program's one-line error would gain seven.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

namespace hopsim {

FramebufferLimits OffscreenContext::limits() {
  FramebufferLimits limits;
  // OSMesa answers these two without a current context.
  GLint max_width = 0;
  GLint max_height = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
  limits.max_width = max_width;
  limits.max_height = max_height;
  return limits;
}

namespace {

std::string size_error(std::string_view option, int width, int height,
                       const FramebufferLimits& limits) {
  return std::string(option) + " " + std::to_string(width) + "x" + std::to_string(height) +
         ": OSMesa cannot allocate that framebuffer (allowed " +
         std::to_string(limits.min_width) + "x" + std::to_string(limits.min_height) + " .. " +
         std::to_string(limits.max_width) + "x" + std::to_string(limits.max_height) + ")";
}

}  // namespace

void OffscreenContext::check_size(int width, int height, std::string_view option) {
  const FramebufferLimits limits = OffscreenContext::limits();
  // OSMesaMakeCurrent accepts sizes beyond its own maximum and then writes
  // past the buffer, so the limits must be enforced here.
  if (width < limits.min_width || height < limits.min_height || width > limits.max_width ||
      height > limits.max_height) {
    throw InputError(size_error(option, width, height, limits));
  }
}

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  check_size(width, height);
  try {
    color_buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  } catch (const std::bad_alloc&) {
    throw InputError(size_error("--size", width, height, limits()));
  }
  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS,
                            24,                  OSMESA_STENCIL_BITS,
                            0,                   OSMESA_ACCUM_BITS,
                            0,                   OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE, 0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw EnvironmentError("OSMesa: cannot create an RGBA context with a 24-bit depth buffer");
  }
  if (!OSMesaMakeCurrent(context_, color_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    OSMesaDestroyContext(context_);
    context_ = nullptr;
    throw InputError(size_error("--size", width, height, limits()));
  }
}

OffscreenContext::~OffscreenContext() {
  if (context_ == nullptr) return;
  // Leave no dangling current context on this thread.
  if (OSMesaGetCurrentContext() == context_) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
  OSMesaDestroyContext(context_);
}

void OffscreenContext::make_current() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, color_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw EnvironmentError("OSMesa: cannot make the " + std::to_string(width_) + "x" +
                           std::to_string(height_) + " context current");
  }
}

}  // namespace hopsim
