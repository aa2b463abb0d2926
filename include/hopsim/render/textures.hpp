// The scene's two textures (ground.png, sky.png): found, read, checked, and
// uploaded into the current OpenGL context with mipmaps.
#pragma once

#include <string>

#include "hopsim/render/png_image.hpp"

namespace hopsim {

// The texture directory used when RenderOptions::textures_dir is empty.
std::string default_textures_dir();

// Reads directory/file_name. Throws EnvironmentError naming the path when it
// is missing, not a PNG, or empty.
RgbImage load_texture_image(const std::string& directory, const std::string& file_name);

enum class TextureWrap { Repeat, ClampToEdge };

// An OpenGL texture, owned: created in the context current at construction
// and deleted with the object, which must happen while that context is current.
class GlTexture {
 public:
  GlTexture() = default;  // no texture (name 0)
  GlTexture(const RgbImage& image, TextureWrap wrap_s, TextureWrap wrap_t);
  ~GlTexture();
  GlTexture(GlTexture&& other) noexcept;
  GlTexture& operator=(GlTexture&& other) noexcept;
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  unsigned int name() const { return name_; }  // GLuint; 0 for no texture
  void bind() const;                           // onto GL_TEXTURE_2D

 private:
  unsigned int name_ = 0;
};

}  // namespace hopsim
