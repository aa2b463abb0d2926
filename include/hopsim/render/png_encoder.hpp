// The frames' PNG encoder: RGB8 rows, SUB-filtered, deflated, framed as PNG
// chunks. Scratch memory is kept between calls: fresh megabyte buffers for
// every frame cost more in page faults than the encoding itself.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

struct libdeflate_compressor;

namespace hopsim {

// The deflate stage (measured in render_bench).
enum class FrameDeflate {
  RunLength,   // HopSim's own (run_length_deflate)
  Libdeflate,  // libdeflate, level 1
};

class PngEncoder {
 public:
  explicit PngEncoder(FrameDeflate deflate = FrameDeflate::RunLength);
  ~PngEncoder();
  PngEncoder(PngEncoder&&) noexcept;
  PngEncoder& operator=(PngEncoder&&) noexcept;

  // Writes the PNG to `path` through AtomicOutputFile (whole or not at all;
  // links stay links, devices are written through). Throws
  // std::invalid_argument for a size that does not match `rgb`, and
  // EnvironmentError naming the path when writing fails.
  void write(const std::string& path, int width, int height, std::span<const std::uint8_t> rgb);

  // The PNG file's bytes, valid until the next call. Identical pixels give identical bytes.
  std::span<const std::uint8_t> encode(int width, int height, std::span<const std::uint8_t> rgb);

 private:
  struct CompressorDeleter {
    void operator()(libdeflate_compressor* compressor) const;
  };
  FrameDeflate deflate_;
  std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor_;  // Libdeflate only
  std::vector<std::uint8_t> filtered_;  // scanlines, each with its filter byte
  std::vector<std::uint8_t> file_;      // the encoded PNG (sized for the worst case)
};

}  // namespace hopsim
