// RGB8 images in memory and as PNG files. Decoding and the compact encoder
// use libpng; frames use a faster encoder of our own (see PngCompression).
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
  // Frames: SUB filter, byte runs and per-block Huffman codes, written by our
  // own deflate encoder; ~3 ms CPU at 640x480 where zlib's fastest level
  // needs ~9 ms on the project's 2-core machine. Files ~15 % larger.
  Fast,
  Small,  // files kept in the repository: libpng, zlib level 9, adaptive filters
};

// Encodes tightly packed RGB8 rows (top to bottom) as a PNG at `path`. The
// bytes go to a temporary file in the same directory that is renamed onto
// `path` once complete, so no partial file is ever visible under the final
// name. Identical pixels give identical bytes.
// Throws EnvironmentError naming the path when anything fails (no space,
// missing directory, `path` is not a regular file); no temporary is left.
void write_png(const std::string& path, int width, int height,
               std::span<const std::uint8_t> rgb,
               PngCompression compression = PngCompression::Fast);
void write_png(const std::string& path, const RgbImage& image,
               PngCompression compression = PngCompression::Fast);

// PngCompression::Fast with its scratch memory kept between calls: fresh
// megabyte buffers for every frame cost more in page faults than the
// encoding itself. Not thread-safe; use one per thread.
class PngEncoder {
 public:
  // Same contract as write_png(path, width, height, rgb, PngCompression::Fast).
  void write(const std::string& path, int width, int height, std::span<const std::uint8_t> rgb);

  // The PNG file's bytes, valid until the next call.
  std::span<const std::uint8_t> encode(int width, int height, std::span<const std::uint8_t> rgb);

 private:
  std::vector<std::uint8_t> filtered_;  // scanlines, each with its filter byte
  std::vector<std::uint8_t> file_;      // the encoded PNG (sized for the worst case)
};

// Decodes any PNG (grey, palette, alpha, 16-bit are converted) to RGB8.
// Throws EnvironmentError naming the path if it is missing or not a PNG.
RgbImage read_png(const std::string& path);

}  // namespace hopsim
