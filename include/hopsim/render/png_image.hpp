// RGB8 images in memory and as PNG files. Reading and the compact encoder use
// libpng; frames use PngEncoder (png_encoder.hpp). Every file is written
// through AtomicOutputFile: whole or not at all, links stay links, devices
// (/dev/stdout) are written through.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hopsim {

struct RgbImage {
  int width = 0;                     // px
  int height = 0;                    // px
  std::vector<std::uint8_t> pixels;  // width x height x 3 bytes, rows top to bottom, no padding
};

enum class PngCompression {
  Fast,   // frames: PngEncoder (SUB filter, deflated for speed)
  Small,  // files kept in the repository: libpng, zlib level 9, adaptive filters
};

// Throws std::invalid_argument naming `what` unless width and height are
// positive and rgb holds exactly width x height x 3 bytes.
void check_rgb_image(const std::string& what, int width, int height,
                     std::span<const std::uint8_t> rgb);

// Encodes tightly packed RGB8 rows (top to bottom) as a PNG at `path`.
// Identical pixels give identical bytes. Throws EnvironmentError naming the
// path when anything fails (no space, missing directory); nothing is left
// half-written.
void write_png(const std::string& path, int width, int height,
               std::span<const std::uint8_t> rgb,
               PngCompression compression = PngCompression::Fast);
void write_png(const std::string& path, const RgbImage& image,
               PngCompression compression = PngCompression::Fast);

// Decodes any PNG (grey, palette, alpha, 16-bit are converted) to RGB8.
// Throws EnvironmentError naming the path if it is missing or not a PNG.
RgbImage read_png(const std::string& path);

}  // namespace hopsim
