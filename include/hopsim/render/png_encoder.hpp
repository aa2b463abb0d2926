// The frames' PNG encoder: RGB8 rows, SUB-filtered, deflated by libdeflate at
// level 1, framed as PNG chunks. Scratch memory and the compressor are kept
// between calls: fresh megabyte buffers for every frame cost more in page
// faults than the encoding itself. Not thread-safe; use one per thread.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

struct libdeflate_compressor;

namespace hopsim {

class PngEncoder {
 public:
  PngEncoder();  // throws std::bad_alloc if libdeflate cannot allocate its compressor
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
  std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor_;
  std::vector<std::uint8_t> filtered_;  // scanlines, each with its filter byte
  std::vector<std::uint8_t> file_;      // the encoded PNG (sized for the worst case)
};

}  // namespace hopsim
