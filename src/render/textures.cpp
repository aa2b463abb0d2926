#include "hopsim/render/textures.hpp"

// glGenerateMipmap is GL 3.0; libOSMesa exports it, so a prototype is enough.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <utility>

#include "hopsim/core/errors.hpp"

#ifndef HOPSIM_SOURCE_DIR
#error "HOPSIM_SOURCE_DIR must name the source tree (set by CMake)"
#endif

namespace hopsim {

std::string default_textures_dir() { return std::string(HOPSIM_SOURCE_DIR) + "/textures"; }

RgbImage load_texture_image(const std::string& directory, const std::string& file_name) {
  const std::string path = directory + "/" + file_name;
  RgbImage image = read_png(path);  // EnvironmentError naming the path
  if (image.width < 1 || image.height < 1) {
    throw EnvironmentError(path + ": texture is empty");
  }
  return image;
}

namespace {

GLint gl_wrap(TextureWrap wrap) { return wrap == TextureWrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE; }

}  // namespace

GlTexture::GlTexture(const RgbImage& image, TextureWrap wrap_s, TextureWrap wrap_t) {
  GLuint name = 0;
  glGenTextures(1, &name);
  name_ = name;
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB,
               GL_UNSIGNED_BYTE, image.pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);  // far ground would shimmer without mipmaps
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(wrap_s));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(wrap_t));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Nearest mip level: a third of the frame time cheaper than trilinear in
  // llvmpipe, and the level seams vanish in the noise of the textures.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
}

GlTexture::~GlTexture() {
  if (name_ != 0) {
    const GLuint name = name_;
    glDeleteTextures(1, &name);
  }
}

GlTexture::GlTexture(GlTexture&& other) noexcept : name_(std::exchange(other.name_, 0)) {}

GlTexture& GlTexture::operator=(GlTexture&& other) noexcept {
  if (this != &other) {
    GlTexture old(std::move(*this));  // deletes the texture held so far
    name_ = std::exchange(other.name_, 0);
  }
  return *this;
}

void GlTexture::bind() const { glBindTexture(GL_TEXTURE_2D, name_); }

}  // namespace hopsim
